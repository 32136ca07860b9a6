#include "mmmsim/sim/contact_tuning.hpp"

#include <algorithm>

namespace mmmsim::sim {

void tuneForContactQueries(mjModel& m, double margin_m) {
  m.opt.disableflags &= ~(mjDSBL_CONSTRAINT | mjDSBL_CONTACT);
  m.opt.enableflags &= ~mjENBL_OVERRIDE;
  for (int g = 0; g < m.ngeom; ++g) m.geom_margin[g] = std::max(m.geom_margin[g], margin_m);
  for (int p = 0; p < m.npair; ++p) m.pair_margin[p] = std::max(m.pair_margin[p], margin_m);
  // Room for every contact a pose can make (box–box pairs give up to 8 each); only the contact
  // list is sized by this, the constraint solver never runs on such a copy.
  m.nconmax = std::max(m.nconmax, 8 * m.ngeom + 64);
  // No constraint rows, and a stack sized for the broad and narrow phase only (MuJoCo's automatic
  // stack for njmax 2000 is ~20 M numbers = 160 MB, whose allocation alone costs more than
  // checking a long motion).
  m.njmax = 1;
  const long long need = 100000LL + 64LL * (static_cast<long long>(m.nbody) * m.nbody + static_cast<long long>(m.ngeom) * m.ngeom);
  m.nstack = static_cast<int>(std::min<long long>(m.nstack, need));
}

}  // namespace mmmsim::sim

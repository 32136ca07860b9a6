#include "mmmsim/validate/collision_probe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "mmmsim/sim/contact_tuning.hpp"

namespace mmmsim::validate {

namespace {
double finiteClearance_m(double clearance_mm) {
  const double m = clearance_mm * 1e-3;
  if (!std::isfinite(m)) throw std::invalid_argument("clearance must be finite");
  return m;
}
}  // namespace

CollisionProbe::CollisionProbe(const mjModel& model, const std::vector<JointBinding>& joints, double clearance_mm)
    : clearance_m_(finiteClearance_m(clearance_mm)),
      copy_(model, "the checked model", [c = clearance_m_](mjModel& m) { sim::tuneForContactQueries(m, c); }) {
  const mjModel* m = copy_.model();
  for (const JointBinding& b : joints) {
    if (b.qpos_adr < 0 || b.qpos_adr >= m->nq) throw std::invalid_argument("joint " + b.name + " is not bound to qpos");
    qpos_adr_.push_back(b.qpos_adr);
  }
  close_.reserve(static_cast<size_t>(m->nconmax));
}

int CollisionProbe::pose(const double* q) {
  const mjModel* m = copy_.model();
  mjData* d = copy_.data();
  copy_.setQposAt(qpos_adr_, q);
  mj_collision(m, d);
  if (d->warning[mjWARN_CONTACTFULL].number > 0)
    throw std::runtime_error("MuJoCo's contact list is full (nconmax " + std::to_string(m->nconmax) +
                             "); contacts were dropped, so the state cannot be cleared");
  ++states_;
  close_.clear();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (!sim::isSelfContact(*m, con)) continue;  // world, not self
    if (!(con.dist < clearance_m_)) continue;
    close_.push_back({std::min(con.geom1, con.geom2), std::max(con.geom1, con.geom2), con.dist});
  }
  return static_cast<int>(close_.size());
}

double CollisionProbe::minDistance() const {
  const mjModel* m = copy_.model();
  const mjData* d = copy_.data();
  double best = INFINITY;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (!sim::isSelfContact(*m, con)) continue;
    best = std::min(best, con.dist);
  }
  return best;
}

}  // namespace mmmsim::validate

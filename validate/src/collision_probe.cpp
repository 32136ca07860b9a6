#include "mmmsim/validate/collision_probe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mmmsim::validate {

CollisionProbe::CollisionProbe(const mjModel& model, const std::vector<JointBinding>& joints, double clearance_mm)
    : clearance_m_(clearance_mm * 1e-3) {
  if (!std::isfinite(clearance_m_)) throw std::invalid_argument("clearance must be finite");
  m_ = mj_copyModel(nullptr, &model);
  if (!m_) throw std::runtime_error("cannot copy the MuJoCo model");
  m_->opt.disableflags &= ~(mjDSBL_CONSTRAINT | mjDSBL_CONTACT);
  m_->opt.enableflags &= ~mjENBL_OVERRIDE;
  for (int g = 0; g < m_->ngeom; ++g) m_->geom_margin[g] = std::max(m_->geom_margin[g], clearance_m_);
  for (int p = 0; p < m_->npair; ++p) m_->pair_margin[p] = std::max(m_->pair_margin[p], clearance_m_);
  // Room for every contact a pose can make (box–box pairs give up to 8 each); only the contact
  // list is sized by this, the constraint solver never runs here.
  m_->nconmax = std::max(m_->nconmax, 8 * m_->ngeom + 64);
  // The solver never runs on this copy: no constraint rows, and a stack sized for the broad and
  // narrow phase only (MuJoCo's automatic stack for njmax 2000 is ~20 M numbers = 160 MB, whose
  // allocation alone costs more than checking a long motion).
  m_->njmax = 1;
  const long long need = 100000LL + 64LL * (static_cast<long long>(m_->nbody) * m_->nbody + static_cast<long long>(m_->ngeom) * m_->ngeom);
  m_->nstack = static_cast<int>(std::min<long long>(m_->nstack, need));
  d_ = mj_makeData(m_);
  if (!d_) {
    mj_deleteModel(m_);
    throw std::runtime_error("cannot allocate MuJoCo data");
  }
  mju_copy(d_->qpos, m_->qpos0, m_->nq);
  for (const JointBinding& b : joints) {
    if (b.qpos_adr < 0 || b.qpos_adr >= m_->nq) throw std::invalid_argument("joint " + b.name + " is not bound to qpos");
    qpos_adr_.push_back(b.qpos_adr);
  }
  close_.reserve(static_cast<size_t>(m_->nconmax));
}

CollisionProbe::~CollisionProbe() {
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

int CollisionProbe::pose(const double* q) {
  for (size_t j = 0; j < qpos_adr_.size(); ++j) d_->qpos[qpos_adr_[j]] = q[j];
  mj_kinematics(m_, d_);
  mj_collision(m_, d_);
  if (d_->warning[mjWARN_CONTACTFULL].number > 0)
    throw std::runtime_error("MuJoCo's contact list is full (nconmax " + std::to_string(m_->nconmax) +
                             "); contacts were dropped, so the state cannot be cleared");
  ++states_;
  close_.clear();
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    if (m_->geom_bodyid[con.geom1] == 0 || m_->geom_bodyid[con.geom2] == 0) continue;  // world, not self
    if (!(con.dist < clearance_m_)) continue;
    close_.push_back({std::min(con.geom1, con.geom2), std::max(con.geom1, con.geom2), con.dist});
  }
  return static_cast<int>(close_.size());
}

double CollisionProbe::minDistance() const {
  double best = INFINITY;
  for (int c = 0; c < d_->ncon; ++c) {
    const mjContact& con = d_->contact[c];
    if (m_->geom_bodyid[con.geom1] == 0 || m_->geom_bodyid[con.geom2] == 0) continue;
    best = std::min(best, con.dist);
  }
  return best;
}

}  // namespace mmmsim::validate

#include "mmmsim/validate/self_collision_check.hpp"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

namespace mmmsim::validate {
namespace {

/// Most sub-sampled states between two frames before the check gives up (fail-closed): a step
/// this large is a JUMP anyway, and sampling it would take longer than checking a whole motion.
constexpr long long kMaxStatesBetweenFrames = 100000;

struct ModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

/// A private copy of the model with contacts enabled and every geom margin at least the
/// clearance, so that MuJoCo reports every pair closer than the clearance.
std::unique_ptr<mjModel, ModelDeleter> collisionModel(const mjModel& model, double clearance_m) {
  std::unique_ptr<mjModel, ModelDeleter> m(mj_copyModel(nullptr, &model));
  if (!m) throw std::runtime_error("cannot copy the MuJoCo model");
  m->opt.disableflags &= ~(mjDSBL_CONSTRAINT | mjDSBL_CONTACT);
  m->opt.enableflags &= ~mjENBL_OVERRIDE;
  for (int g = 0; g < m->ngeom; ++g) m->geom_margin[g] = std::max(m->geom_margin[g], clearance_m);
  for (int p = 0; p < m->npair; ++p) m->pair_margin[p] = std::max(m->pair_margin[p], clearance_m);
  return m;
}

class StateProbe {
 public:
  StateProbe(const CheckInput& in, ViolationLog& log)
      : in_(in), log_(log), clearance_m_(in.options->clearance_mm * 1e-3),
        m_(collisionModel(*in.model, clearance_m_)), d_(mj_makeData(m_.get())) {
    if (!d_) throw std::runtime_error("cannot allocate MuJoCo data");
    for (const JointBinding& b : in.trajectory->joints) qpos_adr_.push_back(b.qpos_adr);
    mju_copy(d_->qpos, m_->qpos0, m_->nq);
  }

  /// Poses the model at `q` (one value per joint column) and reports close pairs on frames
  /// [frame, frame + (fraction > 0)].
  void evaluate(const double* q, int frame, double fraction) {
    for (size_t j = 0; j < qpos_adr_.size(); ++j) d_->qpos[qpos_adr_[j]] = q[j];
    mj_kinematics(m_.get(), d_.get());
    mj_collision(m_.get(), d_.get());
    if (d_->warning[mjWARN_CONTACTFULL].number > 0)
      throw std::runtime_error("MuJoCo's contact list is full (nconmax " + std::to_string(m_->nconmax) +
                               "); contacts were dropped, so the state cannot be cleared");
    ++states_;
    for (int c = 0; c < d_->ncon; ++c) {
      const mjContact& con = d_->contact[c];
      if (m_->geom_bodyid[con.geom1] == 0 || m_->geom_bodyid[con.geom2] == 0) continue;  // world, not self
      if (!(con.dist < clearance_m_)) continue;
      Violation v;
      v.code = ReasonCode::SelfCollision;
      v.frame_first = v.frame_worst = frame;
      v.frame_last = fraction > 0 ? frame + 1 : frame;
      v.worst_fraction = fraction;
      v.between_frames = fraction > 0;
      v.geom_a = std::min(con.geom1, con.geom2);
      v.geom_b = std::max(con.geom1, con.geom2);
      v.value = con.dist * 1e3;
      v.limit = in_.options->clearance_mm;
      v.excess = v.limit - v.value;
      log_.add(v);
    }
  }

  long long states() const { return states_; }

 private:
  const CheckInput& in_;
  ViolationLog& log_;
  double clearance_m_;
  std::unique_ptr<mjModel, ModelDeleter> m_;
  std::unique_ptr<mjData, DataDeleter> d_;
  std::vector<int> qpos_adr_;
  long long states_ = 0;
};

bool rowFinite(const StateMatrix& q, int k) { return q.row(k).allFinite(); }

}  // namespace

void SelfCollisionCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  const int n = t.jointCount();
  const double step = in.options->collision_step_rad;
  if (!(step > 0)) throw std::invalid_argument("collision step must be > 0");
  StateProbe probe(in, log);
  std::vector<double> q(n);
  for (int k = 0; k < t.frameCount(); ++k) {
    if (!rowFinite(t.q, k)) continue;  // NONFINITE reports it; nothing can be cleared here
    probe.evaluate(&t.q(k, 0), k, 0.0);
    if (!in.options->check_between_frames || k + 1 >= t.frameCount() || !rowFinite(t.q, k + 1)) continue;
    double largest = 0;
    for (int j = 0; j < n; ++j) largest = std::max(largest, std::abs(t.q(k + 1, j) - t.q(k, j)));
    // The tiny slack keeps 0.6 / 0.02 (= 30.000000000000004 in doubles) at 30 parts.
    const double parts = std::ceil(largest / step * (1 - 1e-12));
    if (parts > static_cast<double>(kMaxStatesBetweenFrames))
      throw std::runtime_error("frames " + std::to_string(k) + "–" + std::to_string(k + 1) +
                               ": a joint moves too far to sub-sample for collisions");
    const int count = static_cast<int>(parts);
    for (int i = 1; i < count; ++i) {
      const double s = static_cast<double>(i) / count;
      for (int j = 0; j < n; ++j) q[j] = t.q(k, j) + s * (t.q(k + 1, j) - t.q(k, j));
      probe.evaluate(q.data(), k, s);
    }
  }
  log.countStates(probe.states());
}

}  // namespace mmmsim::validate

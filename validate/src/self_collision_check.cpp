#include "mmmsim/validate/self_collision_check.hpp"

#include "mmmsim/validate/collision_probe.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace mmmsim::validate {
namespace {

/// Most sub-sampled states between two frames before the check gives up (fail-closed): a step
/// this large is a JUMP anyway, and sampling it would take longer than checking a whole motion.
constexpr long long kMaxStatesBetweenFrames = 100000;

/// Reports the probe's close pairs on frames [frame, frame + (fraction > 0)].
void report(const CollisionProbe& probe, double clearance_mm, int frame, double fraction, ViolationLog& log) {
  for (const CollisionProbe::Close& c : probe.close()) {
    Violation v;
    v.code = ReasonCode::SelfCollision;
    v.frame_first = v.frame_worst = frame;
    v.frame_last = fraction > 0 ? frame + 1 : frame;
    v.worst_fraction = fraction;
    v.between_frames = fraction > 0;
    v.geom_a = c.geom_a;
    v.geom_b = c.geom_b;
    v.value = c.dist_m * 1e3;
    v.limit = clearance_mm;
    v.excess = v.limit - v.value;
    log.add(v);
  }
}

bool rowFinite(const StateMatrix& q, int k) { return q.row(k).allFinite(); }

}  // namespace

void SelfCollisionCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  const int n = t.jointCount();
  const double step = in.options->collision_step_rad;
  if (!(step > 0)) throw std::invalid_argument("collision step must be > 0");
  const double clearance_mm = in.options->clearance_mm;
  CollisionProbe probe(*in.model, t.joints, clearance_mm);
  std::vector<double> q(n);
  for (int k = 0; k < t.frameCount(); ++k) {
    if (!rowFinite(t.q, k)) continue;  // NONFINITE reports it; nothing can be cleared here
    if (probe.pose(&t.q(k, 0)) > 0) report(probe, clearance_mm, k, 0.0, log);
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
      if (probe.pose(q.data()) > 0) report(probe, clearance_mm, k, s, log);
    }
  }
  log.countStates(probe.states());
}

}  // namespace mmmsim::validate

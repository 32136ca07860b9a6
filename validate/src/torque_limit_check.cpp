#include "mmmsim/validate/torque_limit_check.hpp"

#include <cmath>

#include "mmmsim/validate/dynamics_track.hpp"

namespace mmmsim::validate {

void TorqueLimitCheck::run(const CheckInput& in, ViolationLog& log) const {
  const Trajectory& t = *in.trajectory;
  std::vector<int> limited;
  for (int j = 0; j < t.jointCount(); ++j)
    if (std::isfinite(in.limits->joint[static_cast<size_t>(j)].torque)) limited.push_back(j);
  if (limited.empty()) return;  // nothing to compare against (ARMAR-III's default profile)
  std::optional<DynamicsTrack> own;
  const DynamicsTrack& track = dynamicsTrackOf(in, own);
  for (int k = 0; k < t.frameCount(); ++k) {
    if (!track.computed[static_cast<size_t>(k)]) continue;
    for (int j : limited) {
      const double tau = std::abs(track.tau(k, j)), limit = in.limits->joint[static_cast<size_t>(j)].torque;
      if (!(tau > limit)) continue;
      Violation v;
      v.code = ReasonCode::TorqueLimit;
      v.frame_first = v.frame_last = v.frame_worst = k;
      v.joint = j;
      v.value = tau;
      v.limit = limit;
      v.excess = tau - limit;
      log.add(v);
    }
  }
}

}  // namespace mmmsim::validate

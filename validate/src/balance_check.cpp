#include "mmmsim/validate/balance_check.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/validate/dynamics_track.hpp"

namespace mmmsim::validate {

void BalanceCheck::run(const CheckInput& in, ViolationLog& log) const {
  if (!in.ground) throw std::invalid_argument("the robot has no ground setup (feet and floor)");
  const models::DynamicsThresholds& th = in.options->dynamics_thresholds ? *in.options->dynamics_thresholds : in.ground->dynamics;
  std::optional<DynamicsTrack> own;
  const DynamicsTrack& track = dynamicsTrackOf(in, own);
  if (!track.legged) throw std::invalid_argument("the robot has no floating base (base_x … base_roll): no contact wrench to check");
  const double negligible_N = th.flight_force_fraction * track.weight_N;
  for (int k = 0; k < in.trajectory->frameCount(); ++k) {
    if (!track.computed[static_cast<size_t>(k)]) continue;
    const Eigen::Vector3d F = track.F_floor_N.row(k).transpose();
    const Eigen::Vector3d M_com = track.M_floor_Nm.row(k).transpose() - Eigen::Vector3d(track.p_floor_com_m.row(k).transpose()).cross(F);
    const double wrench_N = std::max(F.norm(), M_com.norm() / kFlightMomentLever_m);
    if (!std::isfinite(wrench_N)) throw std::runtime_error("the base's wrench is not finite at frame " + std::to_string(k) + " (gimbal lock?)");
    if (wrench_N <= negligible_N) continue;
    auto add = [&](const char* detail, double value, double limit, double excess) {
      Violation v;
      v.code = ReasonCode::Balance;
      v.frame_first = v.frame_last = v.frame_worst = k;
      v.detail = detail;
      v.value = value;
      v.limit = limit;
      v.excess = excess;
      log.add(v);
    };
    if (track.support_polygon_m[static_cast<size_t>(k)].empty()) {
      add("no_support", wrench_N, negligible_N, wrench_N - negligible_N);
      continue;
    }
    if (!(F.z() > 0)) {
      add("pull", F.z(), 0.0, -F.z());
      continue;
    }
    const double ratio = F.head<2>().norm() / F.z(), mu = track.friction[k];
    if (ratio > mu) add("friction", ratio, mu, ratio - mu);
    const double outside_mm = -track.cop_inside_m[k] * 1e3;
    if (outside_mm > -th.cop_margin_mm) add("cop", outside_mm, -th.cop_margin_mm, outside_mm + th.cop_margin_mm);
  }
}

}  // namespace mmmsim::validate

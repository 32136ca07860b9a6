#include "mmmsim/tracker/partial_skin.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::tracker {

SkinBlobObservation skinBlobObservation(const Measurement& m, int entity, const Eigen::Vector3d& p_world_camera_m, double var_m2) {
  SkinBlobObservation b;
  b.p_world_m = m.p_world_m[entity];
  b.ray_world = m.ray_world[entity];
  b.p_world_camera_m = p_world_camera_m;
  b.length_m = m.length_m[entity];
  b.var_m2 = var_m2;
  b.depth_var_m2 = m.depth_sigma_m[entity] * m.depth_sigma_m[entity];
  return b;
}

double projectedSkinLength(const HmcGeometry& g, const HmcPose& pose, Side side, const Eigen::Vector3d& p_world_camera_m) {
  const Eigen::Vector3d dir = pose.R(forearm(side)).col(2);
  const Eigen::Vector3d ray = (pose.p_world_hand_m[side] - p_world_camera_m).normalized();
  const Eigen::Vector3d span = (g.skin_hi_m - g.skin_lo_m) * dir;
  return (span - span.dot(ray) * ray).norm();
}

std::optional<double> partialSkinPoint(const HmcGeometry& g, const HmcPose& pose, Side side, const SkinBlobObservation& blob,
                                       const PartialSkinOptions& o) {
  if (!o.enabled || blob.var_m2 <= 0) return std::nullopt;
  if (blob.length_m >= o.length_fraction * projectedSkinLength(g, pose, side, blob.p_world_camera_m)) return std::nullopt;
  const Eigen::Vector3d dir = pose.R(forearm(side)).col(2);  // P(z) = elbow + z·dir, z ≤ 0 towards the hand
  const double along = dir.dot(blob.ray_world);
  const double sin_axis = std::sqrt(std::max(0.0, 1.0 - along * along));
  // A piece of the blob's length along the axis has its centroid at least half of it from either end.
  const double half = std::min(0.5 * blob.length_m / std::max(sin_axis, o.min_sin), 0.5 * (g.skin_hi_m - g.skin_lo_m));
  const double lo = g.skin_lo_m + half, hi = g.skin_hi_m - half;
  // f(z) = |δ|²/var + (δ·r)²·(1/(var + depth_var) − 1/var), δ = P(z) − measured, r the blob's ray:
  // a parabola in z with positive curvature (1/(var + depth_var) > 0).
  const Eigen::Vector3d d0 = pose.p_world_elbow_m[side] - blob.p_world_m;
  const double k = 1.0 / (blob.var_m2 + blob.depth_var_m2) - 1.0 / blob.var_m2;
  const double a = 1.0 / blob.var_m2 + along * along * k;
  const double b = d0.dot(dir) / blob.var_m2 + d0.dot(blob.ray_world) * along * k;
  return std::clamp(-b / a, lo, hi);
}

}  // namespace mmmsim::tracker

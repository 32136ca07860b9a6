#include "mmmsim/tracker/measurement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mmmsim::tracker {

void setDepthUncertainty(Measurement& m, const StereoRig& rig, double disparity_sigma_px) {
  const PinholeCamera& cam = rig.camera[0];
  // The viewing ray of the left camera through a measured point and the depth error of 1 disparity σ there.
  auto set = [&](const Eigen::Vector3d& p, Eigen::Vector3d& ray, double& sigma) {
    ray = (p - cam.p_world_centre_m).normalized();
    const double z = (cam.R_cam_world * p + cam.t_cam_world_m).z();
    sigma = z * z / (cam.fx * rig.baseline_m) * disparity_sigma_px;
  };
  for (int e = 0; e < kEntityCount; ++e)
    if (m.valid[e]) set(m.p_world_m[e], m.ray_world[e], m.depth_sigma_m[e]);
  for (Side side : kSides) {
    if (m.tip_valid[side]) set(m.p_world_tip_m[side], m.tip_ray_world[side], m.tip_depth_sigma_m[side]);
    if (m.elbow_valid[side]) set(m.p_world_elbow_end_m[side], m.elbow_ray_world[side], m.elbow_depth_sigma_m[side]);
  }
}

void mergeNecks(std::vector<StereoBlob>& blobs, const StereoRig& rig, double min_head_size_m) {
  for (size_t a = 0; a < blobs.size(); ++a) {
    if (blobs[a].size_m < min_head_size_m) continue;
    for (size_t b = 0; b < blobs.size(); ++b) {
      if (b == a || blobs[b].size_m >= 0.7 * blobs[a].size_m) continue;
      const Eigen::Vector3d d = blobs[b].p_world_m - blobs[a].p_world_m;
      const double below = -d.z(), aside = std::hypot(d.x(), d.y());
      if (below < 0.05 || below > 0.25 || aside > 0.08) continue;
      auto merge = [](Blob& into, const Blob& other) {
        const double w = into.area_px + other.area_px;
        into.centroid_px = (into.area_px * into.centroid_px + other.area_px * other.centroid_px) / w;
        into.box |= other.box;
        into.area_px = w;
      };
      StereoBlob& head = blobs[a];
      const StereoBlob& neck = blobs[b];
      // Disparity: area-weighted, so that a refined one survives the merge.
      const double wa = head.left.area_px, wb = neck.left.area_px;
      head.disparity_px = (wa * head.disparity_px + wb * neck.disparity_px) / (wa + wb);
      head.refined = head.refined && neck.refined;
      merge(head.left, neck.left);
      merge(head.right, neck.right);
      const Eigen::Vector2d right_px(head.left.centroid_px.x() - head.disparity_px, head.right.centroid_px.y());
      head.p_world_m = rig.triangulate(head.left.centroid_px, right_px);
      const double depth = (rig.camera[0].R_cam_world * head.p_world_m + rig.camera[0].t_cam_world_m).z();
      head.size_m = 2.0 * std::sqrt(head.left.area_px / 3.141592653589793) * depth / rig.camera[0].fx;
      head.length_m = std::max(head.length_m, neck.length_m);
      blobs.erase(blobs.begin() + static_cast<long>(b));
      if (b < a) --a;
      b = static_cast<size_t>(-1);  // look again: the merged blob may have more parts
    }
  }
}

Measurement labelWithoutPrior(const std::vector<StereoBlob>& blobs, const StereoRig& rig, const LabelOptions& o) {
  Measurement m;
  if (blobs.empty()) return m;
  int head = -1;
  for (int i = 0; i < static_cast<int>(blobs.size()) && i < 3; ++i) {
    if (blobs[i].size_m > o.max_head_size_m) continue;
    if (head < 0 || blobs[i].p_world_m.z() > blobs[head].p_world_m.z()) head = i;
  }
  if (head < 0) return m;
  m.valid[kHead] = true;
  m.p_world_m[kHead] = blobs[head].p_world_m;
  m.size_m[kHead] = blobs[head].size_m;
  m.length_m[kHead] = blobs[head].length_m;
  m.blob[kHead] = head;
  // The person's right axis when facing the left camera: forward = horizontal direction to the camera.
  Eigen::Vector3d forward = rig.camera[0].p_world_centre_m - blobs[head].p_world_m;
  forward.z() = 0;
  if (forward.norm() < 1e-9) forward = Eigen::Vector3d::UnitY();
  forward.normalize();
  const Eigen::Vector3d right = forward.cross(Eigen::Vector3d::UnitZ());
  std::vector<int> hands;
  for (int i = 0; i < static_cast<int>(blobs.size()) && hands.size() < 2; ++i)
    if (i != head && blobs[i].size_m <= o.max_hand_size_m && blobs[i].p_world_m.z() < blobs[head].p_world_m.z() &&
        (blobs[i].p_world_m - blobs[head].p_world_m).norm() <= o.max_hand_from_head_m)
      hands.push_back(i);
  auto side = [&](int i) { return (blobs[i].p_world_m - blobs[head].p_world_m).dot(right); };
  if (hands.size() == 2 && side(hands[0]) > side(hands[1])) std::swap(hands[0], hands[1]);
  if (hands.size() == 2) {
    m.valid[kLeftHand] = m.valid[kRightHand] = true;
    m.p_world_m[kLeftHand] = blobs[hands[0]].p_world_m;
    m.p_world_m[kRightHand] = blobs[hands[1]].p_world_m;
    m.size_m[kLeftHand] = blobs[hands[0]].size_m;
    m.size_m[kRightHand] = blobs[hands[1]].size_m;
    m.length_m[kLeftHand] = blobs[hands[0]].length_m;
    m.length_m[kRightHand] = blobs[hands[1]].length_m;
    m.blob[kLeftHand] = hands[0];
    m.blob[kRightHand] = hands[1];
  } else if (hands.size() == 1) {
    const int e = side(hands[0]) > 0 ? kRightHand : kLeftHand;
    m.valid[e] = true;
    m.p_world_m[e] = blobs[hands[0]].p_world_m;
    m.size_m[e] = blobs[hands[0]].size_m;
    m.length_m[e] = blobs[hands[0]].length_m;
    m.blob[e] = hands[0];
  }
  return m;
}

Measurement labelWithPrior(const std::vector<StereoBlob>& blobs, const std::array<Eigen::Vector3d, kEntityCount>& predicted,
                           const LabelOptions& o) {
  // Brute force over assignments entity → blob index or none (≤ 7³ combinations for 6 blobs).
  const int n = static_cast<int>(blobs.size());
  auto allowed = [&](int e, int b) {
    const double max_size = e == kHead ? o.max_head_size_m : o.max_hand_size_m;
    return blobs[b].size_m <= max_size && (blobs[b].p_world_m - predicted[e]).norm() <= o.gate_m;
  };
  const double miss_cost = o.gate_m * o.gate_m;
  double best = std::numeric_limits<double>::infinity();
  std::array<int, kEntityCount> best_assign{-1, -1, -1};
  std::array<int, kEntityCount> a{};
  for (a[0] = -1; a[0] < n; ++a[0]) {
    if (a[0] >= 0 && !allowed(0, a[0])) continue;
    for (a[1] = -1; a[1] < n; ++a[1]) {
      if (a[1] >= 0 && (a[1] == a[0] || !allowed(1, a[1]))) continue;
      for (a[2] = -1; a[2] < n; ++a[2]) {
        if (a[2] >= 0 && (a[2] == a[0] || a[2] == a[1] || !allowed(2, a[2]))) continue;
        double cost = 0;
        for (int e = 0; e < kEntityCount; ++e)
          cost += a[e] < 0 ? miss_cost : (blobs[a[e]].p_world_m - predicted[e]).squaredNorm();
        if (cost < best) {
          best = cost;
          best_assign = a;
        }
      }
    }
  }
  Measurement m;
  for (int e = 0; e < kEntityCount; ++e) {
    if (best_assign[e] < 0) continue;
    m.valid[e] = true;
    m.p_world_m[e] = blobs[best_assign[e]].p_world_m;
    m.size_m[e] = blobs[best_assign[e]].size_m;
    m.length_m[e] = blobs[best_assign[e]].length_m;
    m.blob[e] = best_assign[e];
  }
  return m;
}

namespace {

// A hand left without a blob whose prediction lies on the blob of the other hand or of the head:
// the two are merged in the images, and the hand shares that blob (Measurement::merged).
void shareMergedBlobs(Measurement& m, const std::vector<StereoBlob>& blobs, const std::array<Eigen::Vector3d, kEntityCount>& predicted,
                      const LabelOptions& o) {
  if (o.merge_margin_m <= 0) return;
  for (Side side : kSides) {
    const int e = handEntity(side);
    if (m.valid[e]) continue;
    const int other = handEntity(side == Side::Left ? Side::Right : Side::Left);
    for (int owner : {other, static_cast<int>(kHead)}) {
      if (!m.valid[owner] || m.blob[owner] < 0) continue;
      const StereoBlob& b = blobs[static_cast<size_t>(m.blob[owner])];
      if ((predicted[e] - b.p_world_m).norm() > 0.5 * b.size_m + o.merge_margin_m) continue;
      m.valid[e] = true;
      m.p_world_m[e] = b.p_world_m;
      m.size_m[e] = b.size_m;
      m.length_m[e] = b.length_m;
      m.blob[e] = m.blob[owner];
      m.merged[side] = true;
      if (owner != kHead) m.merged[sideOfHand(owner)] = true;
      break;
    }
  }
}

}  // namespace

Measurement labelWithPrior(const std::vector<StereoBlob>& blobs, const std::array<Eigen::Vector3d, kEntityCount>& predicted,
                           const LabelOptions& o, const ArmReach& reach) {
  Measurement m = labelWithPrior(blobs, predicted, o);
  const int n = static_cast<int>(blobs.size());
  std::vector<bool> used(static_cast<size_t>(n), false);
  for (int e = 0; e < kEntityCount; ++e)
    if (m.blob[e] >= 0) used[static_cast<size_t>(m.blob[e])] = true;
  auto assign = [&](int e, int b) {
    m.valid[e] = true;
    m.p_world_m[e] = blobs[b].p_world_m;
    m.size_m[e] = blobs[b].size_m;
    m.length_m[e] = blobs[b].length_m;
    m.blob[e] = b;
    used[static_cast<size_t>(b)] = true;
  };
  auto candidate = [&](Side side, int b) {
    if (used[static_cast<size_t>(b)] || blobs[b].size_m > o.max_hand_size_m) return false;
    if (m.valid[kHead] && (blobs[b].p_world_m - m.p_world_m[kHead]).norm() < 0.5 * o.gate_m) return false;
    return (blobs[b].p_world_m - reach.p_world_shoulder_m[side]).norm() <= reach.reach_m + 0.5 * o.gate_m;
  };
  PerSide<std::vector<int>> cand;
  for (Side side : kSides)
    if (!m.valid[handEntity(side)])
      for (int b = 0; b < n; ++b)
        if (candidate(side, b)) cand[side].push_back(b);
  const bool both_missing = !m.valid[kLeftHand] && !m.valid[kRightHand];
  if (both_missing && cand[Side::Left].size() >= 1 && cand[Side::Right].size() >= 1) {
    // The two remaining blobs most to the left and right (if distinct), by their side.
    std::vector<int> all = cand[Side::Left];
    for (int b : cand[Side::Right])
      if (std::find(all.begin(), all.end(), b) == all.end()) all.push_back(b);
    if (all.size() >= 2) {
      const Eigen::Vector3d mid = 0.5 * (reach.p_world_shoulder_m[Side::Left] + reach.p_world_shoulder_m[Side::Right]);
      auto side_of = [&](int b) { return (blobs[b].p_world_m - mid).dot(reach.right_world); };
      const int left = *std::min_element(all.begin(), all.end(), [&](int a, int b) { return side_of(a) < side_of(b); });
      const int right = *std::max_element(all.begin(), all.end(), [&](int a, int b) { return side_of(a) < side_of(b); });
      if (left != right && candidate(Side::Left, left) && candidate(Side::Right, right)) {
        assign(kLeftHand, left);
        assign(kRightHand, right);
      }
      shareMergedBlobs(m, blobs, predicted, o);
      return m;
    }
  }
  for (Side side : kSides) {
    const int e = handEntity(side);
    if (m.valid[e]) continue;
    int best = -1;
    double best_d = std::numeric_limits<double>::infinity();
    for (int b : cand[side]) {
      if (!candidate(side, b)) continue;
      const double d = (blobs[b].p_world_m - predicted[e]).norm();
      if (d < best_d) {
        best_d = d;
        best = b;
      }
    }
    if (best >= 0) assign(e, best);
  }
  shareMergedBlobs(m, blobs, predicted, o);
  return m;
}

}  // namespace mmmsim::tracker

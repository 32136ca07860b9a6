#include "mmmsim/tracker/cues.hpp"

#include "mmmsim/tracker/cut_planes.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::tracker {

namespace {

// (1 − g)² for the 8-bit gradient values.
struct GradientCostTable {
  std::array<float, 256> cost;
  GradientCostTable() {
    for (int i = 0; i < 256; ++i) {
      const double g = i / 255.0;
      cost[i] = static_cast<float>((1.0 - g) * (1.0 - g));
    }
  }
};
const GradientCostTable kTable;

}  // namespace

double evaluateEnergy(const HmcGeometry& g, const HmcPose& pose, const FrameObservation& frame, const CueOptions& o, EnergyParts* parts) {
  EnergyParts e;
  if (o.gradient) {
    std::array<double, kPartCount> sum{};
    std::array<int, kPartCount> count{};
    for (int c = 0; c < 2; ++c) {
      const GradientMap& map = frame.gradient[c];
      const PinholeCamera& cam = frame.rig->camera[c];
      for (const Primitive& prim : g.primitives) {
        if (!prim.contour) continue;
        const int part = partOf(prim.segment);
        double& s = sum[part];
        int& n = count[part];
        forEachContourPoint(place(prim, pose), cam, o.contour, [&](const Eigen::Vector2d& px) {
          if (o.skip_outside_image && !cam.inImage(px)) return;
          s += kTable.cost[map.at(px.x(), px.y())];
          ++n;
        });
      }
    }
    const double arm_share = 0.5 * (1.0 - o.torso_gradient_share);
    const double share[kPartCount] = {o.torso_gradient_share, arm_share, arm_share};
    double all = 0;
    for (int p = 0; p < kPartCount; ++p) {
      const double mean = count[p] > 0 ? sum[p] / count[p] : 1.0;
      e.part[p] += o.gradient_weight * share[p] * mean;
      all += sum[p];
      e.contour_points += count[p];
    }
    e.gradient = e.contour_points > 0 ? all / e.contour_points : 1.0;
  }
  if (o.distance) {
    const auto points = entityPoints(pose);
    const double var = o.distance_sigma_m * o.distance_sigma_m;
    static constexpr int kEntityPart[kEntityCount] = {kPartTorso, kPartLeftArm, kPartRightArm};
    const Measurement& m = frame.measurement;
    // |f − c|² with the component along the viewing ray weighted by the larger depth variance.
    auto rayDistance = [&](const Eigen::Vector3d& model, const Eigen::Vector3d& measured, const Eigen::Vector3d& ray, double sd) {
      return rayWeightedSquaredDistance(model - measured, ray, var, sd * sd);
    };
    for (int i = 0; i < kEntityCount; ++i) {
      if (!m.valid[i]) continue;
      // A cut hand blob: its centroid is that of the part in view (cut_planes.hpp). Cut by a side
      // border, with short sleeves, its elbow end, which the cut does not bias, is used instead: the
      // common-view crop line follows the elbow's disparity, not the cut forearm's. (A top or
      // bottom border cuts both images along the same rows.)
      if (i != kHead && m.cut[i] && m.cut_by_column[sideOfHand(i)] && m.elbow_valid[sideOfHand(i)]) continue;
      Eigen::Vector3d model = points[i];
      if (i != kHead && m.merged[sideOfHand(i)]) {
        // Two hands (or hand and face) in one blob: anywhere near its centroid is consistent.
        const Eigen::Vector3d delta = model - m.p_world_m[i];
        const double inside_m = o.merge_inside_fraction * m.size_m[i], n = delta.norm();
        if (n <= inside_m) continue;
        const double d = rayDistance(m.p_world_m[i] + delta * ((n - inside_m) / n), m.p_world_m[i], m.ray_world[i], m.depth_sigma_m[i]);
        e.distance += d;
        e.part[kEntityPart[i]] += d;
        continue;
      }
      if (i != kHead && !m.cut[i]) {
        const Side side = sideOfHand(i);
        const SkinBlobObservation blob = skinBlobObservation(m, i, frame.rig->camera[0].p_world_centre_m, var);
        if (const auto z = partialSkinPoint(g, pose, side, blob, o.partial_skin))
          model = pose.p_world_elbow_m[side] + *z * pose.R(forearm(side)).col(2);
      } else if (i != kHead && m.cut_planes[sideOfHand(i)] > 0)
        model += visibleSkinOffset(g, pose, sideOfHand(i), m.cut_plane[sideOfHand(i)].data(), m.cut_planes[sideOfHand(i)]);
      const double d = rayDistance(model, m.p_world_m[i], m.ray_world[i], m.depth_sigma_m[i]);
      e.distance += d;
      e.part[kEntityPart[i]] += d;
    }
    for (Side side : kSides) {
      if (o.tip_weight <= 0) break;
      double d = 0;
      if (m.tip_valid[side])
        d += o.tip_weight * rayDistance(pose.p_world_hand_tip_cue_m[side], m.p_world_tip_m[side], m.tip_ray_world[side], m.tip_depth_sigma_m[side]);
      if (m.elbow_valid[side])
        d += o.tip_weight *
             rayDistance(pose.p_world_elbow_cue_m[side], m.p_world_elbow_end_m[side], m.elbow_ray_world[side], m.elbow_depth_sigma_m[side]);
      e.distance += d;
      e.part[kEntityPart[handEntity(side)]] += d;
    }
    for (Side side : kSides) {
      if (o.out_of_view_weight <= 0) break;
      if (!m.out_of_view[side]) continue;
      if (o.out_of_view_depth_sigma_m > 0) {
        const double depth = handDepthFromShoulder(frame.rig->camera[0], pose, side) - m.held_depth_m[side];
        const double d = depth * depth / (o.out_of_view_depth_sigma_m * o.out_of_view_depth_sigma_m);
        e.distance += d;
        e.part[kEntityPart[handEntity(side)]] += d;
      }
      // Metric depth inside the view: the smaller of the two cameras' (negative = outside one).
      double inside_m = 1e9;
      for (int c = 0; c < 2; ++c) {
        const PinholeCamera& cam = frame.rig->camera[c];
        double z = 0;
        const Eigen::Vector2d px = cam.project(pose.p_world_hand_m[side], &z);
        if (z <= 0) {
          inside_m = -1;
          break;
        }
        const double inside_px = std::min({px.x() + 0.5, cam.width - 0.5 - px.x(), px.y() + 0.5, cam.height - 0.5 - px.y()});
        inside_m = std::min(inside_m, inside_px * z / cam.fx);
      }
      if (inside_m <= 0) continue;
      const double d = o.out_of_view_weight * inside_m * inside_m / var;
      e.distance += d;
      e.part[kEntityPart[handEntity(side)]] += d;
    }
  }
  if (o.upright_sigma_rad > 0) {
    const double cos_tilt = std::clamp(pose.R(Segment::Torso)(2, 2), -1.0, 1.0);
    const double tilt = std::acos(cos_tilt) / o.upright_sigma_rad;
    e.prior = tilt * tilt;
    e.part[kPartTorso] += e.prior;
  }
  e.total = e.part[0] + e.part[1] + e.part[2];
  if (parts) *parts = e;
  return e.total;
}

}  // namespace mmmsim::tracker

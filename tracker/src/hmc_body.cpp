#include "mmmsim/tracker/hmc_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::tracker {

double Primitive::sideArea() const {
  const double pi = std::numbers::pi;
  const double length = (p1_seg_m - p0_seg_m).norm();
  switch (shape) {
    case Shape::Sphere: return pi * r0_m * r0_m;
    case Shape::Cone: return (r0_m + r1_m) * length;
    case Shape::Capsule: return 2 * r0_m * length + pi * r0_m * r0_m;
    case Shape::Ellipsoid: return pi * radii_m.x() * radii_m.z();
  }
  return 0;
}

void HmcGeometry::updateSkinCentroids(bool short_sleeves_) {
  short_sleeves = short_sleeves_;
  double head_area = 0, hand_area = 0;
  Eigen::Vector3d head_sum = Eigen::Vector3d::Zero(), hand_sum = Eigen::Vector3d::Zero();
  for (const Primitive& p : primitives) {
    const double a = p.sideArea();
    if (p.skin == Skin::Head) {
      head_area += a;
      head_sum += a * p.centre();
    }
    // Hand regions of the left forearm (the right one mirrors it; points on the axis agree).
    const bool hand = p.skin == Skin::Hand || (short_sleeves && p.skin == Skin::Forearm);
    if (hand && p.segment == Segment::LeftForearm) {
      hand_area += a;
      hand_sum += a * p.centre();
    }
  }
  p_torso_head_cue_m = head_area > 0 ? Eigen::Vector3d(head_sum / head_area) : p_torso_head_m;
  p_forearm_hand_cue_m = hand_area > 0 ? Eigen::Vector3d(hand_sum / hand_area)
                                       : Eigen::Vector3d(0, 0, -(forearm_m + wrist_to_hand_m));
  // On the forearm axis (the hand's 0.004 H palm offset is dropped), as the arm IK assumes.
  p_forearm_hand_cue_m.x() = p_forearm_hand_cue_m.y() = 0;
  // The skin region's extent along the forearm axis; the tip cue is the middle of its distal cap
  // (the widths of forearm and hand differ little, so the cap's area centroid is its middle).
  double lo = 0, hi = 0, r_forearm = 0;
  bool any = false;
  for (const Primitive& p : primitives) {
    if (p.skin == Skin::Forearm && p.segment == Segment::LeftForearm) r_forearm = std::max({r_forearm, p.r0_m, p.r1_m});
    const bool hand = p.skin == Skin::Hand || (short_sleeves && p.skin == Skin::Forearm);
    if (!hand || p.segment != Segment::LeftForearm) continue;
    const double r = std::max(p.r0_m, p.r1_m);
    const double a = std::min(p.p0_seg_m.z(), p.p1_seg_m.z()) - r, b = std::max(p.p0_seg_m.z(), p.p1_seg_m.z()) + r;
    lo = any ? std::min(lo, a) : a;
    hi = any ? std::max(hi, b) : b;
    any = true;
  }
  p_forearm_elbow_cue_m = Eigen::Vector3d(0, 0, -r_forearm);
  skin_lo_m = any ? lo : -(forearm_m + wrist_to_hand_m);
  skin_hi_m = short_sleeves ? 0.0 : -forearm_m;
  p_forearm_hand_tip_cue_m = any ? Eigen::Vector3d(0, 0, lo + 0.5 * kTipCapFraction * (hi - lo)) : p_forearm_hand_cue_m;
}

void setHumanAppearance(HmcGeometry& g) {
  const double H = g.height_m;
  g.primitives.clear();
  auto add = [&](Segment s, Shape shape, Eigen::Vector3d p0, Eigen::Vector3d p1, double r0, double r1, Skin skin,
                 bool contour = true) {
    Primitive p;
    p.segment = s;
    p.shape = shape;
    p.p0_seg_m = p0 * H;
    p.p1_seg_m = p1 * H;
    p.r0_m = r0 * H;
    p.r1_m = r1 * H;
    p.skin = skin;
    p.contour = contour;
    g.primitives.push_back(p);
  };
  // Torso and pelvis (fractions of H above the root): the renderer's flesh ellipsoids over the
  // MMM's trunk capsules.
  Primitive thorax;
  thorax.segment = Segment::Torso;
  thorax.shape = Shape::Ellipsoid;
  thorax.p0_seg_m = thorax.p1_seg_m = Eigen::Vector3d(0, 0, 0.205) * H;
  thorax.radii_m = Eigen::Vector3d(0.090, 0.060, 0.105) * H;
  g.primitives.push_back(thorax);
  Primitive pelvis = thorax;
  pelvis.p0_seg_m = pelvis.p1_seg_m = Eigen::Vector3d(0, 0, 0.030) * H;
  pelvis.radii_m = Eigen::Vector3d(0.095, 0.062, 0.065) * H;
  g.primitives.push_back(pelvis);
  // Head capsule on the skull base (0.340 H) and the neck from 0.310 H.
  add(Segment::Head, Shape::Capsule, {0, 0.010, 0.385}, {0, 0.010, 0.420}, 0.050, 0.050, Skin::Head);
  add(Segment::Head, Shape::Cone, {0, 0, 0.310}, {0, 0, 0.340}, 0.024, 0.024, Skin::Head);
  for (Side side : kSides) {
    const double ua = g.upper_arm_m / H, fa = g.forearm_m / H;
    add(upperArm(side), Shape::Cone, {0, 0, 0}, {0, 0, -ua}, 0.025, 0.021, Skin::None);
    add(forearm(side), Shape::Sphere, {0, 0, 0}, {0, 0, 0}, 0.020, 0.020, Skin::Forearm, false);
    add(forearm(side), Shape::Cone, {0, 0, 0}, {0, 0, -fa}, 0.019, 0.017, Skin::Forearm);
    add(forearm(side), Shape::Sphere, {0, 0, -fa}, {0, 0, -fa}, 0.016, 0.016, Skin::Hand, false);
    add(forearm(side), Shape::Capsule, {0, 0.004, -fa - 0.005}, {0, 0.004, -fa - 0.035}, 0.017, 0.017, Skin::Hand, false);
    add(forearm(side), Shape::Capsule, {0, 0.004, -fa - 0.030}, {0, 0.004, -fa - 0.093}, 0.015, 0.015, Skin::Hand);
    g.primitives.back().cap0 = false;  // inside the palm
  }
  g.updateSkinCentroids(false);
}

HmcGeometry HmcGeometry::fromHeight(double H) {
  HmcGeometry g;
  g.height_m = H;
  // KIT reference model (SPEC §2): root → P 0.040 → VT6 0.060 → clavicle 0.188 up, 0.087 + 0.023 aside.
  const double shoulder_up = (0.040 + 0.060 + 0.188) * H;
  const double shoulder_side = (0.087 + 0.023) * H;
  g.p_torso_shoulder_m[Side::Left] = {-shoulder_side, 0, shoulder_up};
  g.p_torso_shoulder_m[Side::Right] = {shoulder_side, 0, shoulder_up};
  g.upper_arm_m = 0.188 * H;
  g.forearm_m = 0.145 * H;
  g.wrist_to_hand_m = 0.054 * H;
  // Skull base at 0.340 H above the root; head centre 0.065 H above it, 0.010 H forward.
  g.p_torso_head_m = {0, 0.010 * H, 0.405 * H};
  setHumanAppearance(g);
  const double pi = std::numbers::pi;
  auto deg = [](double d) { return d * std::numbers::pi / 180.0; };
  g.lower << -10, -10, 0, -pi, -pi, -pi, deg(-70), deg(-70), deg(0), deg(0), deg(-70), deg(-60), deg(-160), deg(0);
  g.upper << 10, 10, 3, pi, pi, pi, deg(190), deg(60), deg(160), deg(160), deg(190), deg(70), deg(0), deg(160);
  return g;
}

void forwardKinematics(const HmcGeometry& g, const HmcState& q, HmcPose& pose, const Eigen::Matrix3d& R_world_ref) {
  const Eigen::Matrix3d R_world_torso = R_world_ref * composeEuler(kXZY, q.segment<3>(kBTx));
  const Eigen::Vector3d p_world_base = q.head<3>();
  pose.R_world_segment[static_cast<int>(Segment::Torso)] = R_world_torso;
  pose.p_world_segment_m[static_cast<int>(Segment::Torso)] = p_world_base;
  pose.R_world_segment[static_cast<int>(Segment::Head)] = R_world_torso;
  pose.p_world_segment_m[static_cast<int>(Segment::Head)] = p_world_base;
  pose.p_world_head_m = p_world_base + R_world_torso * g.p_torso_head_m;
  pose.p_world_head_cue_m = p_world_base + R_world_torso * g.p_torso_head_cue_m;
  for (Side side : kSides) {
    const int s = shoulderIndex(side);
    const Eigen::Matrix3d R_world_ua = R_world_torso * composeEuler(kXZY, q.segment<3>(s));
    const double e = q[elbowIndex(side)];
    const double ce = std::cos(e), se = std::sin(e);
    Eigen::Matrix3d R_ua_fa;
    R_ua_fa << 1, 0, 0, 0, ce, -se, 0, se, ce;
    const Eigen::Matrix3d R_world_fa = R_world_ua * R_ua_fa;
    const Eigen::Vector3d p_shoulder = p_world_base + R_world_torso * g.p_torso_shoulder_m[side];
    const Eigen::Vector3d p_elbow = p_shoulder - g.upper_arm_m * R_world_ua.col(2);
    const Eigen::Vector3d p_wrist = p_elbow - g.forearm_m * R_world_fa.col(2);
    pose.p_world_shoulder_m[side] = p_shoulder;
    pose.p_world_elbow_m[side] = p_elbow;
    pose.p_world_wrist_m[side] = p_wrist;
    pose.p_world_hand_m[side] = p_wrist - g.wrist_to_hand_m * R_world_fa.col(2);
    pose.p_world_hand_cue_m[side] = p_elbow + R_world_fa * g.p_forearm_hand_cue_m;
    pose.p_world_hand_tip_cue_m[side] = p_elbow + g.p_forearm_hand_tip_cue_m.z() * R_world_fa.col(2);
    pose.p_world_elbow_cue_m[side] = p_elbow + g.p_forearm_elbow_cue_m.z() * R_world_fa.col(2);
    pose.R_world_segment[static_cast<int>(upperArm(side))] = R_world_ua;
    pose.p_world_segment_m[static_cast<int>(upperArm(side))] = p_shoulder;
    pose.R_world_segment[static_cast<int>(forearm(side))] = R_world_fa;
    pose.p_world_segment_m[static_cast<int>(forearm(side))] = p_elbow;
  }
}

void clampToLimits(const HmcGeometry& g, HmcState& q) { q = q.cwiseMax(g.lower).cwiseMin(g.upper); }

HmcState fromHmcFileVector(const Eigen::Matrix<double, kHmcDof, 1>& v) {
  HmcState q = v;
  q.head<3>() *= 1e-3;
  return q;
}

Eigen::Matrix<double, kHmcDof, 1> toHmcFileVector(const HmcState& q) {
  Eigen::Matrix<double, kHmcDof, 1> v = q;
  v.head<3>() *= 1e3;
  return v;
}

}  // namespace mmmsim::tracker

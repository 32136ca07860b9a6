#include "mmmsim/tracker/hmc_body.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace mmmsim::tracker {

Eigen::Matrix3d rotationXZY(double alpha, double beta, double gamma) {
  const double ca = std::cos(alpha), sa = std::sin(alpha);
  const double cb = std::cos(beta), sb = std::sin(beta);
  const double cg = std::cos(gamma), sg = std::sin(gamma);
  // Rx(a)·Rz(b)·Ry(g), multiplied out.
  Eigen::Matrix3d R;
  R << cb * cg, -sb, cb * sg,
      ca * sb * cg + sa * sg, ca * cb, ca * sb * sg - sa * cg,
      sa * sb * cg - ca * sg, sa * cb, sa * sb * sg + ca * cg;
  return R;
}

namespace {
double deg(double d) { return d * std::numbers::pi / 180.0; }
}  // namespace

HmcGeometry HmcGeometry::fromHeight(double H) {
  HmcGeometry g;
  g.height_m = H;
  // KIT reference model (SPEC §2): root → P 0.040 → VT6 0.060 → clavicle 0.188 up, 0.087 + 0.023 aside.
  const double shoulder_up = (0.040 + 0.060 + 0.188) * H;
  const double shoulder_side = (0.087 + 0.023) * H;
  g.p_torso_shoulder_m[0] = {-shoulder_side, 0, shoulder_up};
  g.p_torso_shoulder_m[1] = {shoulder_side, 0, shoulder_up};
  g.upper_arm_m = 0.188 * H;
  g.forearm_m = 0.145 * H;
  g.wrist_to_hand_m = 0.054 * H;
  // Skull base at 0.340 H above the root, head top at 0.470 H: centre half way.
  g.p_torso_head_m = {0, 0, 0.405 * H};

  auto add = [&](Segment s, Shape shape, Eigen::Vector3d p0, Eigen::Vector3d p1, double r0, double r1, bool skin = false) {
    g.primitives.push_back({s, shape, p0, p1, r0, r1, skin});
  };
  add(Segment::Torso, Shape::Cone, {0, 0, 0.0}, {0, 0, shoulder_up - 0.02 * H}, 0.085 * H, 0.095 * H);
  add(Segment::Head, Shape::Sphere, g.p_torso_head_m, g.p_torso_head_m, 0.060 * H, 0.060 * H, true);
  for (int side = 0; side < 2; ++side) {
    add(upperArm(side), Shape::Cone, {0, 0, 0}, {0, 0, -g.upper_arm_m}, 0.030 * H, 0.026 * H);
    add(forearm(side), Shape::Cone, {0, 0, 0}, {0, 0, -g.forearm_m}, 0.024 * H, 0.019 * H);
    add(forearm(side), Shape::Capsule, {0, 0, -g.forearm_m - 0.016 * H}, {0, 0, -g.forearm_m - 0.092 * H}, 0.022 * H, 0.022 * H, true);
  }

  const double pi = std::numbers::pi;
  g.lower << -5, -5, 0, -pi, -pi, -pi, deg(-70), deg(-70), deg(0), deg(0), deg(-70), deg(-60), deg(-160), deg(0);
  g.upper << 5, 5, 2.5, pi, pi, pi, deg(190), deg(60), deg(160), deg(160), deg(190), deg(70), deg(0), deg(160);
  return g;
}

void forwardKinematics(const HmcGeometry& g, const HmcState& q, HmcPose& pose, const Eigen::Matrix3d& R_world_ref) {
  const Eigen::Matrix3d R_world_torso = R_world_ref * rotationXZY(q[kBTx], q[kBTz], q[kBTy]);
  const Eigen::Vector3d p_world_base = q.head<3>();
  pose.R_world_segment[static_cast<int>(Segment::Torso)] = R_world_torso;
  pose.p_world_segment_m[static_cast<int>(Segment::Torso)] = p_world_base;
  pose.R_world_segment[static_cast<int>(Segment::Head)] = R_world_torso;
  pose.p_world_segment_m[static_cast<int>(Segment::Head)] = p_world_base;
  pose.p_world_head_m = p_world_base + R_world_torso * g.p_torso_head_m;
  for (int side = 0; side < 2; ++side) {
    const int s = shoulderIndex(side);
    const Eigen::Matrix3d R_world_ua = R_world_torso * rotationXZY(q[s], q[s + 1], q[s + 2]);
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

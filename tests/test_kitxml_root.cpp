// The KIT root-rotation convention, proved on the real KIT-ML motion: read as Simox roll-pitch-yaw
// (Rz·Ry·Rx) the subject stands upright and walks along its own forward axis; read literally as
// X'Z'Y' angles it would lie on its side. Also: conversions both ways and the angle choice.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/kit_root_rotation.hpp"
#include "mmmsim/converters/kit_xml.hpp"

namespace fs = std::filesystem;
using namespace mmmsim;
using namespace mmmsim::converters;

namespace {
const fs::path kKitFile = fs::path(MMMSIM_SHARED_DIR) / "data/external/mmm/kitml_00001_mmm.xml";
double deg(double rad) { return rad * 180.0 / M_PI; }
double tiltDeg(const Eigen::Matrix3d& R_world_pelvis) {
  return deg(std::acos(std::clamp(R_world_pelvis.col(2).dot(Eigen::Vector3d::UnitZ()), -1.0, 1.0)));
}
}  // namespace

TEST(KitRootRotation, Kitml00001StandsUprightInEveryFrame) {
  const KitImport in = readKitAsMmm(kKitFile);
  double max_tilt = 0, max_tilt_literal = 0, min_tilt_literal = 180;
  for (int f = 0; f < in.motion.frameCount(); ++f) {
    const Eigen::Vector3d xzy(in.motion.frames(f, 3), in.motion.frames(f, 4), in.motion.frames(f, 5));
    max_tilt = std::max(max_tilt, tiltDeg(composeEuler(kXZY, xzy)));
  }
  // The same three numbers of the file taken as MMM X'Z'Y' angles, without conversion.
  const KitMotion raw = readKitXml(kKitFile);
  for (int f = 0; f < raw.frameCount(); ++f) {
    const double t = tiltDeg(composeEuler(kXZY, raw.root_rotation_rad.row(f).transpose()));
    max_tilt_literal = std::max(max_tilt_literal, t);
    min_tilt_literal = std::min(min_tilt_literal, t);
  }
  RecordProperty("max_pelvis_tilt_deg", std::to_string(max_tilt));
  std::printf("pelvis z vs world z: max %.2f deg over %d frames (literal X'Z'Y' reading: %.1f..%.1f deg)\n", max_tilt,
              in.motion.frameCount(), min_tilt_literal, max_tilt_literal);
  EXPECT_LT(max_tilt, 15.0);
  EXPECT_GT(min_tilt_literal, 60.0);
}

TEST(KitRootRotation, Kitml00001TiltIsAPitchNotASidewaysLean) {
  // Uprightness alone does not tell Rz·Ry·Rx from Rx·Ry·Rz (both tilt z the same). What does:
  // read as roll-pitch-yaw the tilt (4…13°) is about the pelvis's own lateral axis (a forward
  // pitch) with < 3° sideways; read as Rx·Ry·Rz the same walk would lean sideways by up to 12°
  // throughout, which a walking subject does not do.
  const KitMotion raw = readKitXml(kKitFile);
  double max_side_rpy = 0, max_side_xyz = 0;
  for (int f = 0; f < raw.frameCount(); ++f) {
    const double r = raw.root_rotation_rad(f, 0), p = raw.root_rotation_rad(f, 1), y = raw.root_rotation_rad(f, 2);
    const Eigen::Matrix3d R_rpy = kitRootRotationMatrix(Eigen::Vector3d(r, p, y));
    const Eigen::Matrix3d R_xyz = Rx(r) * Ry(p) * Rz(y);
    // Sideways lean: elevation of the pelvis's right (x) axis above the ground plane.
    max_side_rpy = std::max(max_side_rpy, std::abs(deg(std::asin(R_rpy(2, 0)))));
    max_side_xyz = std::max(max_side_xyz, std::abs(deg(std::asin(R_xyz(2, 0)))));
  }
  std::printf("max sideways lean: %.1f deg as roll-pitch-yaw, %.1f deg as Rx*Ry*Rz\n", max_side_rpy, max_side_xyz);
  EXPECT_LT(max_side_rpy, 3.0);
  EXPECT_GT(max_side_xyz, 8.0);
}

TEST(KitRootRotation, Kitml00001WalksAlongThePelvisForwardAxis) {
  // Over the whole motion the root moves (in the ground plane) along the pelvis's +y axis, the
  // MMM's forward direction: evidence for the yaw's sign and for x = right, y = forward.
  const KitImport in = readKitAsMmm(kKitFile);
  const Motion& m = in.motion;
  const int last = m.frameCount() - 1;
  const Eigen::Vector2d travel(m.frames(last, 0) - m.frames(0, 0), m.frames(last, 1) - m.frames(0, 1));
  Eigen::Vector2d forward = Eigen::Vector2d::Zero();
  for (int f = 0; f <= last; ++f) {
    const Eigen::Matrix3d R = composeEuler(kXZY, Eigen::Vector3d(m.frames(f, 3), m.frames(f, 4), m.frames(f, 5)));
    forward += R.col(1).head<2>();
  }
  const double angle = deg(std::acos(travel.normalized().dot(forward.normalized())));
  std::printf("travel %.0f mm, angle between travel and mean pelvis forward axis %.1f deg\n", travel.norm(), angle);
  ASSERT_GT(travel.norm(), 500.0);
  EXPECT_LT(angle, 30.0);
}

TEST(KitRootRotation, RollPitchYawIsRzRyRx) {
  const Eigen::Vector3d rpy(0.3, -0.2, 1.1);
  const Eigen::Matrix3d expected = Rz(1.1) * Ry(-0.2) * Rx(0.3);
  EXPECT_LT((kitRootRotationMatrix(rpy) - expected).norm(), 1e-15);
}

TEST(KitRootRotation, ConversionsAreInversesAndContinuous) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  double worst = 0;
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d rpy(u(rng) * 0.3, u(rng) * 0.3, u(rng));
    const Eigen::Vector3d xzy = mmmRootAnglesFromKit(rpy, Eigen::Vector3d::Zero());
    EXPECT_LT(rotationDistance(composeEuler(kXZY, xzy), kitRootRotationMatrix(rpy)), 1e-13);
    const Eigen::Vector3d back = kitRootRotationFromMmm(xzy, rpy);
    worst = std::max(worst, (back - rpy).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst, 1e-12);
  // A subject turning on the spot through ±π keeps a continuous yaw (no jump of 2π).
  Eigen::Vector3d hint = Eigen::Vector3d::Zero();
  double previous = 0;
  for (int k = 0; k <= 400; ++k) {
    const double yaw = 0.02 * k;  // 0 … 8 rad, more than a full turn
    hint = mmmRootAnglesFromKit(Eigen::Vector3d(0.05, 0.0, yaw), hint);
    const Eigen::Matrix3d R = composeEuler(kXZY, hint);
    EXPECT_LT(rotationDistance(R, kitRootRotationMatrix(Eigen::Vector3d(0.05, 0.0, yaw))), 1e-12);
    if (k > 0) {
      EXPECT_LT((hint - Eigen::Vector3d(hint[0], previous, hint[2])).norm(), 0.1) << k;
    }
    previous = hint[1];
  }
}

TEST(KitRootRotation, NearestEulerAnglesAtGimbalLockKeepsTheHintsFirstAngle) {
  const Eigen::Vector3d hint(0.4, 0.0, 0.0);
  const Eigen::Matrix3d R = composeEuler(kXZY, Eigen::Vector3d(0.4, M_PI / 2, -0.1));
  const Eigen::Vector3d q = nearestEulerAngles(kXZY, R, hint);
  EXPECT_NEAR(q[0], 0.4, 1e-12);
  EXPECT_LT(rotationDistance(composeEuler(kXZY, q), R), 1e-12);
}

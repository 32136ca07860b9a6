// f3: task space 6D → MMM arm with the Soechting–Flanders elbow: reachable targets are met to
// 1e-6 mm (checked with the MMM description's own forward kinematics), the elbow is the point of
// the swivel circle nearest the prediction, unreachable targets are flagged.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/converters/f3_task6d.hpp"
#include "mmmsim/converters/layout_ranges.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mmm_model.hpp"

using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

constexpr double kDeg = M_PI / 180.0;

const models::ModelDescription& mmm() {
  static const models::ModelDescription d = [] {
    models::MmmParams p;
    p.allowed_collisions = false;  // kinematics only
    return models::buildMmm(p);
  }();
  return d;
}

// World poses of the MMM bodies for a 52-vector (mm, rad).
std::vector<models::Pose> poses(const Eigen::Matrix<double, 52, 1>& q) {
  Eigen::VectorXd qpos = Eigen::VectorXd::Zero(mmm().dof());
  for (int i = 0; i < 52; ++i)
    qpos[mmm().jointIndex(mmmLayout()->componentName(i))] = q[i] * (mmmLayout()->componentKind(i) == JointKind::Translation ? 1e-3 : 1.0);
  return models::forwardKinematics(mmm(), qpos);
}
const models::Pose& body(const std::vector<models::Pose>& p, const std::string& name) { return p[static_cast<size_t>(mmm().bodyIndex(name))]; }

}  // namespace

TEST(SoechtingFlanders, TableAndDirections) {
  // Straight ahead at shoulder height, 50 cm: θ = −4 + 55 = 51°, η = 13.2°, β = 39.4 + 27 = 66.4°, α = −10°.
  const ArmPosturePrediction p = predictArmPosture(Eigen::Vector3d(0, 500, 0), 1);
  EXPECT_NEAR(p.distance_cm, 50, 1e-12);
  EXPECT_NEAR(p.theta_deg, 51.0, 1e-12);
  EXPECT_NEAR(p.eta_deg, 13.2, 1e-12);
  EXPECT_NEAR(p.beta_deg, 66.4, 1e-12);
  EXPECT_NEAR(p.alpha_deg, -10.0, 1e-12);
  // Upper arm 51° from hanging, yawed 13.2° outwards (right arm: +x); the left arm mirrors it.
  EXPECT_NEAR(p.upperarm_dir.z(), -std::cos(51 * kDeg), 1e-12);
  EXPECT_GT(p.upperarm_dir.x(), 0);
  const ArmPosturePrediction l = predictArmPosture(Eigen::Vector3d(0, 500, 0), 0);
  EXPECT_NEAR(l.upperarm_dir.x(), -p.upperarm_dir.x(), 1e-15);
  // A target to the arm's own side has a positive azimuth on both sides.
  EXPECT_NEAR(predictArmPosture(Eigen::Vector3d(300, 300, 0), 1).azimuth_deg, 45, 1e-12);
  EXPECT_NEAR(predictArmPosture(Eigen::Vector3d(-300, 300, 0), 0).azimuth_deg, 45, 1e-12);
  EXPECT_NEAR(predictArmPosture(Eigen::Vector3d(0, 300, 300), 0).elevation_deg, 45, 1e-12);
}

TEST(F3Task6d, ReachableTargetsAreMetExactlyWithTheSoechtingFlandersElbow) {
  std::mt19937_64 rng(6);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const JointLayout& L = *mmmLayout();
  const std::vector<AngleRange> ranges = layoutRanges(L, mmm());
  for (int side = 0; side < 2; ++side) {
    const std::string S = side == 0 ? "L" : "R";
    // 10⁴ random targets, each the wrist pose of a random arm configuration (elbow 5°–155°)
    // on a randomly posed torso.
    Motion task(task6dLayout(), 10000), torso(mmmLayout(), 10000);
    for (int f = 0; f < 10000; ++f) {
      task.timestamps_ms[static_cast<size_t>(f)] = torso.timestamps_ms[static_cast<size_t>(f)] = f;
      Eigen::Matrix<double, 52, 1> q = Eigen::Matrix<double, 52, 1>::Zero();
      for (int k = 0; k < 3; ++k) q[k] = 2000 * (u(rng) - 0.5);
      for (const char* j : {"RT", "P", "VT6", (side == 0 ? "LSC" : "RSC")})
        for (int k = 0; k < 3; ++k) q[L.at(j).offset + k] = 0.6 * (u(rng) - 0.5);
      for (int k = 0; k < 3; ++k) q[L.at(S + "S").offset + k] = 2 * M_PI * (u(rng) - 0.5);
      q[L.at(S + "E").offset] = (5 + 150 * u(rng)) * kDeg;
      q[L.at(S + "E").offset + 1] = 2 * M_PI * (u(rng) - 0.5);
      q[L.at(S + "W").offset] = 2 * M_PI * (u(rng) - 0.5);
      q[L.at(S + "W").offset + 1] = 2 * M_PI * (u(rng) - 0.5);
      const auto p = poses(q);
      const models::Pose& hand = body(p, S + "W");
      const Eigen::Vector3d angles = decomposeEuler(EulerSequence{{Axis::Z, Axis::Y, Axis::X}}, hand.R).solution[0];
      task.frames.row(f) << hand.p_m.x() * 1000, hand.p_m.y() * 1000, hand.p_m.z() * 1000, angles[0], angles[1], angles[2];
      torso.frames.row(f) = q.transpose();
    }
    F3Options opt;
    opt.side = side;
    std::vector<F3FrameReport> reports;
    const Motion out = taskToMmm(task, &torso, mmm(), opt, &reports);
    double worst_pos = 0, worst_ori = 0, worst_elbow_gap = 0, worst_reported = 0;
    for (int f = 0; f < 10000; ++f) {
      const F3FrameReport& r = reports[static_cast<size_t>(f)];
      ASSERT_TRUE(r.reachable) << "frame " << f;
      const auto p = poses(out.frames.row(f).transpose());
      const Eigen::Vector3d target(task.frames(f, 0), task.frames(f, 1), task.frames(f, 2));
      worst_pos = std::max(worst_pos, (body(p, S + "W").p_m * 1000 - target).norm());
      const Eigen::Matrix3d R_target = composeEuler(opt.euler, task.frames.row(f).tail<3>().transpose());
      worst_ori = std::max(worst_ori, rotationDistance(body(p, S + "W").R, R_target));
      worst_reported = std::max(worst_reported, r.position_error_mm);
      // The elbow (by the description's FK) is the reported one and is the circle point nearest
      // the Soechting–Flanders prediction.
      const Eigen::Vector3d elbow = body(p, S + "E").p_m * 1000, shoulder = body(p, S + "S").p_m * 1000;
      EXPECT_LT((elbow - r.p_world_elbow_mm).norm(), 1e-6);
      const Eigen::Vector3d n = (target - shoulder).normalized();
      const Eigen::Vector3d centre = shoulder + (elbow - shoulder).dot(n) * n;
      const double radius = (elbow - centre).norm();
      Eigen::Vector3d v = r.p_world_elbow_predicted_mm - centre;
      v -= v.dot(n) * n;
      const Eigen::Vector3d nearest = centre + radius * v.normalized();
      worst_elbow_gap = std::max(worst_elbow_gap, (nearest - elbow).norm());
    }
    std::printf("f3 side %s: 10⁴ reachable targets, worst wrist error %.3g mm (reported %.3g), worst hand orientation %.3g rad, "
                "elbow vs nearest S–F circle point %.3g mm\n", S.c_str(), worst_pos, worst_reported, worst_ori, worst_elbow_gap);
    EXPECT_LT(worst_pos, 1e-6);
    EXPECT_LT(worst_reported, 1e-6);
    EXPECT_LT(worst_ori, 1e-9);
    EXPECT_LT(worst_elbow_gap, 1e-6);
  }
}

TEST(F3Task6d, UnreachableTargetsAreFlaggedAndApproached) {
  const Motion zero_torso(mmmLayout(), 1);
  Motion task(task6dLayout(), 3);
  task.timestamps_ms = {0, 10, 20};
  const auto p0 = poses(Eigen::Matrix<double, 52, 1>::Zero());
  const Eigen::Vector3d shoulder = body(p0, "RS").p_m * 1000;
  const double reach = 0.333 * 1750;  // upper arm + forearm at H = 1.75 m
  task.frames.row(0) << shoulder.x(), shoulder.y() + reach + 100, shoulder.z(), 0, 0, 0;  // 100 mm too far
  task.frames.row(1) << shoulder.x(), shoulder.y() + 10, shoulder.z(), 0, 0, 0;          // too close (elbow ≤ 160°)
  task.frames.row(2) << shoulder.x(), shoulder.y() + 0.8 * reach, shoulder.z(), 0, 0, 0; // fine
  std::vector<F3FrameReport> reports;
  F3Options opt;
  taskToMmm(task, &zero_torso, mmm(), opt, &reports);
  EXPECT_FALSE(reports[0].reachable);
  EXPECT_TRUE(reports[0].marked());
  EXPECT_NEAR(reports[0].position_error_mm, 100, 1e-6);  // the arm stretched towards it
  EXPECT_FALSE(reports[1].reachable);
  EXPECT_GT(reports[1].position_error_mm, 0);
  EXPECT_TRUE(reports[2].reachable);
  EXPECT_LT(reports[2].position_error_mm, 1e-6);
}

TEST(F3Task6d, ReadsTheTaskSpaceTextFormatAndChecksTheTorsoFrames) {
  const Motion task = parseMotionText("100 400 1200 0 0 0 0\n120 410 1190 0.1 0 0 10\n", task6dLayout(), "hand.txt");
  EXPECT_EQ(task.frameCount(), 2);
  EXPECT_THROW(parseMotionText("100 400 1200 0 0 0 0\n1 2 3\n", task6dLayout(), "hand.txt"), InputError);
  const Motion torso(mmmLayout(), 3);
  EXPECT_THROW(taskToMmm(task, &torso, mmm(), F3Options{}, nullptr), InputError);
  // Without a torso motion: the standing zero pose; only the arm's 7 values change.
  const Motion out = taskToMmm(task, nullptr, mmm(), F3Options{}, nullptr);
  EXPECT_EQ(out.timestamps_ms, task.timestamps_ms);
  EXPECT_NEAR(out.frames(0, 2), 0.530 * 1750, 1e-9);
  const JointLayout& L = *mmmLayout();
  for (int i = 3; i < 52; ++i) {
    const bool right_arm = (i >= L.at("RS").offset && i < L.at("RS").offset + 3) || (i >= L.at("RE").offset && i < L.at("RW").offset + 2);
    if (!right_arm) {
      EXPECT_EQ(out.frames(0, i), 0.0) << L.componentName(i);
    }
  }
}

// The hmc arm IK used for particle proposals: for random in-limit arms, solving for the forward
// kinematics' hand position with the forward kinematics' swivel gives back the same elbow and hand.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/tracker/arm_ik.hpp"

using namespace mmmsim::tracker;

TEST(TrackerArmIk, ReproducesElbowAndHandOfRandomArms) {
  for (bool short_sleeves : {false, true}) {
  HmcGeometry g = HmcGeometry::fromHeight(1.8);
  g.updateSkinCentroids(short_sleeves);
  std::mt19937_64 rng(7);
  int checked = 0;
  for (int trial = 0; trial < 500; ++trial) {
    HmcState q;
    for (int d = 0; d < kHmcDof; ++d) q[d] = std::uniform_real_distribution<double>(g.lower[d], g.upper[d])(rng);
    q.head<3>() << 0.3, 2.0, 0.95;
    HmcPose pose;
    forwardKinematics(g, q, pose);
    for (Side side : kSides) {
      if (q[elbowIndex(side)] < 0.05) continue;  // a straight arm leaves the twist free
      const Eigen::Matrix3d& R_t = pose.R(Segment::Torso);
      const double swivel = swivelAngle(R_t, pose.p_world_shoulder_m[side], pose.p_world_elbow_m[side], pose.p_world_hand_cue_m[side]);
      HmcState start = q;
      start.segment<4>(shoulderIndex(side)).setZero();
      const ArmIkResult ik = solveArmIk(g, side, R_t, pose.p_world_shoulder_m[side], pose.p_world_hand_cue_m[side], swivel, start);
      ASSERT_TRUE(ik.reachable);
      HmcState q2 = q;
      q2.segment<3>(shoulderIndex(side)) = ik.shoulder_xzy;
      q2[elbowIndex(side)] = ik.elbow;
      HmcPose pose2;
      forwardKinematics(g, q2, pose2);
      EXPECT_LT((pose2.p_world_hand_m[side] - pose.p_world_hand_m[side]).norm(), 1e-6) << "trial " << trial;
      EXPECT_LT((pose2.p_world_elbow_m[side] - pose.p_world_elbow_m[side]).norm(), 1e-6) << "trial " << trial;
      EXPECT_NEAR(ik.elbow, q[elbowIndex(side)], 1e-6);
      EXPECT_TRUE(ik.in_limits) << "trial " << trial;
      ++checked;
    }
  }
  EXPECT_GT(checked, 500);
  }
}

TEST(TrackerArmIk, UnreachableTargetIsMarkedAndPointedAt) {
  const HmcGeometry g = HmcGeometry::fromHeight(1.75);
  HmcState q = HmcState::Zero();
  HmcPose pose;
  forwardKinematics(g, q, pose);
  const Eigen::Vector3d target = pose.p_world_shoulder_m[Side::Right] + Eigen::Vector3d(0, 2.0, 0);  // 2 m ahead
  const ArmIkResult ik = solveArmIk(g, Side::Right, pose.R(Segment::Torso), pose.p_world_shoulder_m[Side::Right], target, 0.0, q);
  EXPECT_FALSE(ik.reachable);
  q.segment<3>(kRSx) = ik.shoulder_xzy;
  q[kREx] = ik.elbow;
  forwardKinematics(g, q, pose);
  const Eigen::Vector3d dir = (pose.p_world_hand_m[Side::Right] - pose.p_world_shoulder_m[Side::Right]).normalized();
  EXPECT_GT(dir.y(), 0.999);
}

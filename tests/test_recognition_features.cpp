// The recognizer's converter module MMM → features, and the MMM mirror.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/recognition/features.hpp"
#include "mmmsim/recognition/mmm_mirror.hpp"

namespace mmmsim::recognition {
namespace {

// A random upper-body MMM frame: every rotation within ±0.8 rad, root anywhere.
Eigen::VectorXd randomFrame(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> angle(-0.8, 0.8), mm(-2000, 2000);
  Eigen::VectorXd q(52);
  for (int c = 0; c < 52; ++c) q[c] = mmmLayout()->componentKind(c) == JointKind::Translation ? mm(rng) : angle(rng);
  return q;
}

Motion randomMotion(std::mt19937_64& rng, int frames) {
  Motion m(mmmLayout(), frames);
  for (int i = 0; i < frames; ++i) {
    m.timestamps_ms[static_cast<size_t>(i)] = 10.0 * i;
    m.frames.row(i) = randomFrame(rng).transpose();
  }
  return m;
}

TEST(RecognitionFeatures, AreRootRelativePointsOfTheModelInBodyHeights) {
  // Against the real-size model's own kinematics at two heights: feature = R_heading^T (p − p_root) / H.
  std::mt19937_64 rng(1);
  const MmmToFeatures features;
  ASSERT_EQ(features.points()[3], "r_hand");
  for (double H : {1.5, 2.0}) {
    models::MmmParams params;
    params.height_m = H;
    params.allowed_collisions = false;
    const models::ModelDescription d = models::buildMmm(params);
    for (int trial = 0; trial < 50; ++trial) {
      Eigen::VectorXd q = randomFrame(rng);
      q.segment<3>(3) << 0, 0, 0;  // no root rotation: the heading frame is the world frame up to the torso's twist
      const int p = mmmLayout()->at("P").offset, vt6 = mmmLayout()->at("VT6").offset;
      q.segment<3>(p).setZero();
      q.segment<3>(vt6).setZero();
      Eigen::VectorXd qpos = Eigen::VectorXd::Zero(d.dof());
      for (int j = 0; j < d.dof(); ++j) {
        const int c = mmmLayout()->componentIndex(d.joint(j).name);
        qpos[j] = mmmLayout()->componentKind(c) == JointKind::Translation ? q[c] / 1000.0 : q[c];
      }
      const auto poses = models::forwardKinematics(d, qpos);
      const Eigen::Vector3d hand = models::siteWorldPosition(d, poses, "score_RHand");
      const Eigen::Vector3d root = models::siteWorldPosition(d, poses, "score_root");
      Eigen::VectorXd f(features.dim());
      features.frame(q.data(), f.data());
      EXPECT_LT((f.segment<3>(9) - (hand - root) / H).norm(), 1e-12);
    }
  }
}

TEST(RecognitionFeatures, DoNotChangeWithHeightPlacementOrHeading) {
  // The same joint angles with another root position and the whole body turned about world z.
  std::mt19937_64 rng(2);
  const MmmToFeatures features;
  const int rt = mmmLayout()->at("RT").offset;
  std::uniform_real_distribution<double> yaw(-3.1, 3.1);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomFrame(rng);
    Eigen::VectorXd moved = q;
    moved.head<3>() = 1.3 * q.head<3>() + Eigen::Vector3d(500, -300, 200);
    const Eigen::Matrix3d R = Rz(yaw(rng)) * composeEuler(kXZY, q.segment<3>(rt));
    moved.segment<3>(rt) = decomposeEuler(kXZY, R).solution[0];
    Eigen::VectorXd a(features.dim()), b(features.dim());
    features.frame(q.data(), a.data());
    features.frame(moved.data(), b.data());
    EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(RecognitionFeatures, MirrorOfTheMotionIsTheMirrorOfTheFeatures) {
  std::mt19937_64 rng(3);
  const Motion m = randomMotion(rng, 40);
  const Motion mm = mirrorMmm(m);
  EXPECT_EQ(mirrorMmm(mm).frames, m.frames);  // an involution, bit for bit
  FeatureOptions all;
  all.groups = {"arms", "trunk", "head", "legs"};
  const FeatureSequence f = mmmToFeatures(m, all), fm = mmmToFeatures(mm, all);
  EXPECT_LT((mirrored(f).values - fm.values).cwiseAbs().maxCoeff(), 1e-12);
  FeatureOptions flag = all;
  flag.mirror = true;
  EXPECT_LT((mmmToFeatures(m, flag).values - fm.values).cwiseAbs().maxCoeff(), 1e-12);
  // The left hand of the zero pose is on the left (−x), the right hand mirrors it.
  Motion zero(mmmLayout(), 2);
  zero.timestamps_ms = {0, 10};
  const FeatureSequence z = mmmToFeatures(zero);
  EXPECT_LT(z.values(0, 3), -0.1);
  EXPECT_DOUBLE_EQ(z.values(0, 3), -z.values(0, 9));
}

TEST(RecognitionFeatures, SelectGroupsResampleAndRejectBadInput) {
  std::mt19937_64 rng(4);
  FeatureOptions arms;
  arms.groups = {"arms"};
  arms.rate_hz = 25;
  const FeatureSequence f = mmmToFeatures(randomMotion(rng, 101), arms);  // 1 s
  EXPECT_EQ(f.points, (std::vector<std::string>{"l_elbow", "l_hand", "r_elbow", "r_hand"}));
  EXPECT_EQ(f.frameCount(), 26);
  EXPECT_DOUBLE_EQ(f.durationS(), 1.0);
  FeatureOptions bad;
  bad.groups = {"tail"};
  EXPECT_THROW(MmmToFeatures{bad}, UsageError);
  bad.groups = {};
  EXPECT_THROW(MmmToFeatures{bad}, UsageError);
  bad = {};
  bad.weights["l_hand"] = -1;
  EXPECT_THROW(MmmToFeatures{bad}, UsageError);
  Motion one(mmmLayout(), 1);
  one.timestamps_ms = {0};
  EXPECT_THROW(mmmToFeatures(one), InputError);
  Motion hmc(hmcLayout(), 5);
  hmc.timestamps_ms = {0, 1, 2, 3, 4};
  EXPECT_THROW(mmmToFeatures(hmc), InputError);
}

}  // namespace
}  // namespace mmmsim::recognition

// Property tests of the Euler library: every sequence, random rotations, near gimbal lock.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/core/rotation.hpp"

using namespace mmmsim;

namespace {

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::Quaterniond q(n(rng), n(rng), n(rng), n(rng));
  return q.normalized().toRotationMatrix();
}

double maxAbs(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

}  // namespace

TEST(Rotation, ElementaryRotationsAreRightHanded) {
  EXPECT_LT((Rz(M_PI / 2) * Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitY()).norm(), 1e-15);
  EXPECT_LT((Rx(M_PI / 2) * Eigen::Vector3d::UnitY() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((Ry(M_PI / 2) * Eigen::Vector3d::UnitZ() - Eigen::Vector3d::UnitX()).norm(), 1e-15);
}

TEST(Rotation, TwelveDistinctSequences) {
  const auto& all = EulerSequence::all();
  for (size_t i = 0; i < all.size(); ++i)
    for (size_t j = i + 1; j < all.size(); ++j) EXPECT_FALSE(all[i] == all[j]);
  EXPECT_EQ(kXZY.name(), "XZY");
  EXPECT_EQ(EulerSequence::parse("X'Z'Y'"), kXZY);
  EXPECT_EQ(EulerSequence::parse("zxy"), kZXY);
  EXPECT_FALSE(EulerSequence::parse("XXY").has_value());
  EXPECT_FALSE(EulerSequence::parse("XYZW").has_value());
}

TEST(Rotation, ComposeIsIntrinsicProduct) {
  const Eigen::Vector3d q(0.3, -0.7, 1.1);
  EXPECT_LT(maxAbs(composeEuler(kXZY, q), Rx(0.3) * Rz(-0.7) * Ry(1.1)), 1e-15);
  // Intrinsic X'Z'Y' equals extrinsic y-z-x: rotate about fixed y first, then z, then x.
  const Eigen::Matrix3d extrinsic = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()) *
                                     Eigen::AngleAxisd(-0.7, Eigen::Vector3d::UnitZ()) *
                                     Eigen::AngleAxisd(1.1, Eigen::Vector3d::UnitY())).toRotationMatrix();
  EXPECT_LT(maxAbs(composeEuler(kXZY, q), extrinsic), 1e-15);
}

TEST(Rotation, RandomRotationsRecomposeWithBothSolutionsAllSequences) {
  std::mt19937_64 rng(42);
  for (const EulerSequence& seq : EulerSequence::all()) {
    double worst = 0;
    for (int n = 0; n < 100000 / 12 + 1; ++n) {
      const Eigen::Matrix3d R = randomRotation(rng);
      const EulerSolutions s = decomposeEuler(seq, R);
      for (const auto& q : s.solution) {
        worst = std::max(worst, maxAbs(composeEuler(seq, q), R));
        for (int k = 0; k < 3; ++k) {
          EXPECT_GT(q[k], -M_PI - 1e-15);
          EXPECT_LE(q[k], M_PI);
        }
      }
      // The two branches are different angle triples (away from gimbal lock).
      if (!s.gimbal_lock) {
        EXPECT_GT((s.solution[0] - s.solution[1]).norm(), 1e-6);
      }
    }
    EXPECT_LT(worst, 1e-12) << seq.name();
  }
}

TEST(Rotation, NearGimbalLockRecomposes) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> angle(-M_PI, M_PI), tiny(-1e-9, 1e-9);
  for (const EulerSequence& seq : EulerSequence::all()) {
    const double lock = seq.isTaitBryan() ? M_PI / 2 : 0.0;
    double worst = 0;
    for (int n = 0; n < 20000; ++n) {
      const double sign = (n % 2) ? 1.0 : -1.0;
      const double b = seq.isTaitBryan() ? sign * lock + tiny(rng) : (n % 2 ? std::abs(tiny(rng)) : M_PI - std::abs(tiny(rng)));
      const Eigen::Matrix3d R = composeEuler(seq, Eigen::Vector3d(angle(rng), b, angle(rng)));
      for (const auto& q : decomposeEuler(seq, R).solution) worst = std::max(worst, maxAbs(composeEuler(seq, q), R));
    }
    EXPECT_LT(worst, 1e-12) << seq.name();
  }
}

TEST(Rotation, ExactGimbalLockIsDefined) {
  const Eigen::Matrix3d R = composeEuler(kXZY, Eigen::Vector3d(0.4, M_PI / 2, -0.2));
  const EulerSolutions s = decomposeEuler(kXZY, R);
  EXPECT_TRUE(s.gimbal_lock);
  EXPECT_EQ(s.solution[0][0], 0.0);
  EXPECT_NEAR(s.solution[0][1], M_PI / 2, 1e-12);
  EXPECT_LT(maxAbs(composeEuler(kXZY, s.solution[0]), R), 1e-12);
}

TEST(Rotation, RecoversAnglesInsidePrincipalRange) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> a(-3.0, 3.0), b(-1.5, 1.5);
  for (int n = 0; n < 10000; ++n) {
    const Eigen::Vector3d q(a(rng), b(rng), a(rng));
    const Eigen::Vector3d r = decomposeEuler(kXZY, composeEuler(kXZY, q)).solution[0];
    EXPECT_LT((q - r).cwiseAbs().maxCoeff(), 1e-9);
  }
}

TEST(Rotation, WrapAngle) {
  EXPECT_DOUBLE_EQ(wrapAngle(M_PI), M_PI);
  EXPECT_DOUBLE_EQ(wrapAngle(-M_PI), M_PI);
  EXPECT_NEAR(wrapAngle(3 * M_PI + 0.1), -M_PI + 0.1, 1e-12);
  EXPECT_NEAR(wrapAngle(-0.25), -0.25, 0);
}

TEST(Rotation, RotationDistance) {
  EXPECT_NEAR(rotationDistance(Eigen::Matrix3d::Identity(), Rx(0.3)), 0.3, 1e-15);
  EXPECT_NEAR(rotationDistance(Ry(0.1), Ry(0.1 + 1e-10)), 1e-10, 1e-16);
  EXPECT_NEAR(rotationDistance(Eigen::Matrix3d::Identity(), Rz(M_PI)), M_PI, 1e-12);
}

TEST(Rotation, WrittenOutXZYEqualsComposeEuler) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> angle(-4, 4);
  for (int i = 0; i < 10000; ++i) {
    const Eigen::Vector3d q(angle(rng), angle(rng), angle(rng));
    const Eigen::Matrix3d reference = composeEuler(kXZY, q);
    const double s[3] = {std::sin(q[0]), std::sin(q[1]), std::sin(q[2])};
    const double c[3] = {std::cos(q[0]), std::cos(q[1]), std::cos(q[2])};
    EXPECT_LT((composeXZY(s, c) - reference).cwiseAbs().maxCoeff(), 1e-15) << q.transpose();
    EXPECT_EQ(composeXZY(q[0], q[1], q[2]), composeXZY(s, c));
    EXPECT_LT((RzFromCosSin(std::cos(q[0]), std::sin(q[0])) - Rz(q[0])).cwiseAbs().maxCoeff(), 1e-16);
  }
}

// The general three-axis orientation solver: the seed's closed-form ARMAR-III shoulder
// (SPEC §5, eqs. (1)–(3)) for both sides, random chains with fixed rotations, singular and
// unreachable targets, bad axes.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/converters/three_axis_solver.hpp"
#include "mmmsim/core/rotation.hpp"

using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

Eigen::Matrix3d randomRotation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
}

Eigen::Vector3d randomUnit(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  return Eigen::Vector3d(n(rng), n(rng), n(rng)).normalized();
}

double angleGap(const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
  double worst = 0;
  for (int k = 0; k < 3; ++k) worst = std::max(worst, std::abs(wrapAngle(a[k] - b[k])));
  return worst;
}

double maxAbs(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

// The seed's ARMAR-III shoulder as a chain: R_S(c, α, β, γ) = Ry(cπ/6)·Rx(−π/2)·Rz(−cα)·Rx(β)·Ry(cγ).
ThreeAxisChain seedShoulder(double c) {
  return ThreeAxisChain::simple(Eigen::Vector3d(0, 0, -c), Eigen::Vector3d::UnitX(), Eigen::Vector3d(0, c, 0),
                                Ry(c * M_PI / 6) * Rx(-M_PI / 2));
}

// The seed's closed form, eqs. (1)–(3), for the left side (c = 1): R_L = Rx(−π/2)ᵀ·Ry(π/6)ᵀ·R_LS'
// = R_Z'X'Y'(−α, β, γ) with r2 = sα·cβ, r5 = cα·cβ, r7 = −cβ·sγ, r8 = sβ, r9 = cβ·cγ. For the right
// side (c = −1) "analogously": R_R = Rx(−π/2)ᵀ·Ry(−π/6)ᵀ·R_RS' = R_Z'X'Y'(α, β, −γ), so
// r2 = −sα·cβ, r5 = cα·cβ, r7 = cβ·sγ, r9 = cβ·cγ. The upper signs are the cos β > 0 branch.
std::array<Eigen::Vector3d, 2> seedClosedForm(double c, const Eigen::Matrix3d& R_S) {
  const Eigen::Matrix3d R = Rx(-M_PI / 2).transpose() * Ry(c * M_PI / 6).transpose() * R_S;
  const double r2 = R(0, 1), r5 = R(1, 1), r7 = R(2, 0), r8 = R(2, 1), r9 = R(2, 2);
  std::array<Eigen::Vector3d, 2> out;
  for (int k = 0; k < 2; ++k) {
    const double s = k == 0 ? 1.0 : -1.0;  // the ± of eqs. (1)–(3)
    const double beta = std::atan2(r8, s * std::sqrt(r2 * r2 + r5 * r5));
    const double alpha = std::atan2(s * c * r2, s * r5);
    const double gamma = std::atan2(-s * c * r7, s * r9);
    out[k] = Eigen::Vector3d(alpha, beta, gamma);
  }
  return out;
}

}  // namespace

TEST(ThreeAxisSolver, ReproducesTheSeedsClosedFormShoulderBothSolutionsBothSides) {
  std::mt19937_64 rng(2007);
  for (double c : {1.0, -1.0}) {
    const ThreeAxisChain chain = seedShoulder(c);
    double worst = 0, worst_recompose = 0;
    for (int n = 0; n < 10000; ++n) {
      const Eigen::Matrix3d R_S = randomRotation(rng);
      const auto closed = seedClosedForm(c, R_S);
      // Sanity of the closed form itself: both triples rebuild R_S through the seed's kinematics.
      for (const auto& s : closed)
        ASSERT_LT(maxAbs(Ry(c * M_PI / 6) * Rx(-M_PI / 2) * Rz(-c * s[0]) * Rx(s[1]) * Ry(c * s[2]), R_S), 1e-12);
      const ThreeAxisSolutions sol = chain.solve(R_S);
      ASSERT_TRUE(sol.exact);
      // The solver's angles are (q1, q2, q3) about (−c·z, x, c·y): q1 = α, q2 = β, q3 = γ.
      // Branch "+" of the solver is one of the seed's; match both as a set.
      const double direct = std::max(angleGap(sol.q[0], closed[0]), angleGap(sol.q[1], closed[1]));
      const double swapped = std::max(angleGap(sol.q[0], closed[1]), angleGap(sol.q[1], closed[0]));
      worst = std::max(worst, std::min(direct, swapped));
      for (const auto& q : sol.q) worst_recompose = std::max(worst_recompose, maxAbs(chain.compose(q), R_S));
    }
    std::printf("seed shoulder c = %+.0f: worst angle gap %.3g rad, worst recomposition %.3g\n", c, worst, worst_recompose);
    EXPECT_LT(worst, 1e-12) << "side c = " << c;
    EXPECT_LT(worst_recompose, 1e-13) << "side c = " << c;
  }
}

TEST(ThreeAxisSolver, RandomChainsWithFixedRotationsRecomposeBothSolutions) {
  std::mt19937_64 rng(7);
  double worst = 0;
  for (int chain_n = 0; chain_n < 200; ++chain_n) {
    // Random perpendicular consecutive axes (each in its own joint frame) and fixed rotations.
    const Eigen::Matrix3d A = randomRotation(rng), B = randomRotation(rng), C = randomRotation(rng), D = randomRotation(rng);
    const Eigen::Vector3d a1 = randomUnit(rng);
    const Eigen::Vector3d a2 = B.transpose() * (a1.cross(randomUnit(rng))).normalized();  // B·a2 ⊥ a1
    const Eigen::Vector3d v2 = B * a2;
    const Eigen::Vector3d v3 = v2.cross(randomUnit(rng)).normalized();
    const Eigen::Vector3d a3 = (B * C).transpose() * v3;
    const ThreeAxisChain chain(A, a1, B, a2, C, a3, D);
    for (int n = 0; n < 100; ++n) {
      const Eigen::Matrix3d R = randomRotation(rng);
      const ThreeAxisSolutions sol = chain.solve(R);
      ASSERT_TRUE(sol.exact);
      for (const auto& q : sol.q) {
        worst = std::max(worst, maxAbs(chain.compose(q), R));
        for (int k = 0; k < 3; ++k) {
          EXPECT_GT(q[k], -M_PI);
          EXPECT_LE(q[k], M_PI);
        }
      }
      EXPECT_GT(angleGap(sol.q[0], sol.q[1]), 1e-6);  // two distinct branches away from the singularity
    }
  }
  EXPECT_LT(worst, 1e-13);
}

TEST(ThreeAxisSolver, ForwardThenInverseFindsTheAnglesAmongBothSolutions) {
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  const ThreeAxisChain chain = ThreeAxisChain::simple(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  for (int n = 0; n < 10000; ++n) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const ThreeAxisSolutions sol = chain.solve(chain.compose(q));
    EXPECT_LT(std::min(angleGap(sol.q[0], q), angleGap(sol.q[1], q)), 1e-9);
    // The X'Z'Y' chain agrees with core's Euler decomposition (branch by branch up to order).
    const EulerSolutions e = decomposeEuler(kXZY, chain.compose(q));
    EXPECT_LT(std::min(angleGap(sol.q[0], e.solution[0]), angleGap(sol.q[0], e.solution[1])), 1e-9);
  }
}

TEST(ThreeAxisSolver, SingularTargetGivesDefinedResult) {
  const ThreeAxisChain chain = ThreeAxisChain::simple(Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitY());
  for (double a : {0.0, 0.4, -2.0}) {
    for (double sign : {1.0, -1.0}) {
      // Middle angle ±π/2 aligns the first (x) and last (y) axes: only q1 + q3 (or q1 − q3) is observable.
      const Eigen::Matrix3d R = Rx(a) * Rz(sign * M_PI / 2) * Ry(0.3);
      const ThreeAxisSolutions sol = chain.solve(R);
      EXPECT_TRUE(sol.singular);
      EXPECT_TRUE(sol.exact);
      for (const auto& q : sol.q) {
        EXPECT_EQ(q[0], 0.0);
        EXPECT_LT(maxAbs(chain.compose(q), R), 1e-14);
      }
      EXPECT_LT(angleGap(sol.q[0], sol.q[1]), 1e-7);
    }
  }
  // Next to the singularity: still exact recomposition.
  const Eigen::Matrix3d near = Rx(0.2) * Rz(M_PI / 2 - 1e-9) * Ry(-0.5);
  const ThreeAxisSolutions sol = chain.solve(near);
  EXPECT_FALSE(sol.singular);
  for (const auto& q : sol.q) EXPECT_LT(maxAbs(chain.compose(q), near), 1e-13);
}

TEST(ThreeAxisSolver, ObliqueAxesReportUnreachableTargets) {
  // a2 at 45° to a1: a3's direction can only reach a band, not all of SO(3).
  const Eigen::Vector3d a1 = Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d a2 = Eigen::Vector3d(1, 0, 1).normalized();
  const Eigen::Vector3d a3 = a2.cross(Eigen::Vector3d::UnitY()).normalized();
  const ThreeAxisChain chain = ThreeAxisChain::simple(a1, a2, a3);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(-M_PI, M_PI);
  int reached = 0, unreachable = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d q(u(rng), u(rng), u(rng));
    const ThreeAxisSolutions s1 = chain.solve(chain.compose(q));  // reachable by construction
    EXPECT_TRUE(s1.exact);
    EXPECT_LT(maxAbs(chain.compose(s1.q[0]), chain.compose(q)), 1e-9);
    const Eigen::Matrix3d R = randomRotation(rng);
    const ThreeAxisSolutions s2 = chain.solve(R);
    if (s2.exact) {
      ++reached;
      EXPECT_LT(maxAbs(chain.compose(s2.q[0]), R), 1e-9);
    } else {
      ++unreachable;
      EXPECT_GT(s2.residual_rad, 0.0);
      EXPECT_NEAR(s2.residual_rad, rotationDistance(chain.compose(s2.q[0]), R), 1e-12);
    }
  }
  EXPECT_GT(reached, 100);
  EXPECT_GT(unreachable, 100);
}

TEST(ThreeAxisSolver, RejectsBadAxes) {
  const Eigen::Vector3d x = Eigen::Vector3d::UnitX(), y = Eigen::Vector3d::UnitY();
  EXPECT_THROW(ThreeAxisChain::simple(x, x, y), std::invalid_argument);
  EXPECT_THROW(ThreeAxisChain::simple(x, y, -y), std::invalid_argument);
  EXPECT_THROW(ThreeAxisChain::simple(2 * x, y, x), std::invalid_argument);
}

// f1 (HMC → MMM, the seed's zero-fill) and its projection MMM → HMC.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/core/rotation.hpp"

using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

constexpr double kDeg = M_PI / 180.0;

// MMM shoulder limits of the KIT model (kinematics_facts §2.2), X'Z'Y' order (x, z, y).
HmcRanges shoulderRanges() {
  HmcRanges r{};
  const JointLayout& h = *hmcLayout();
  const int ls = h.at("LS").offset, rs = h.at("RS").offset;
  r[ls + 0] = {-70 * kDeg, 190 * kDeg};
  r[ls + 1] = {-70 * kDeg, 60 * kDeg};
  r[ls + 2] = {0 * kDeg, 160 * kDeg};
  r[rs + 0] = {-70 * kDeg, 190 * kDeg};
  r[rs + 1] = {-60 * kDeg, 70 * kDeg};
  r[rs + 2] = {-160 * kDeg, 0 * kDeg};
  return r;
}

Eigen::Matrix<double, 14, 1> randomHmc(std::mt19937_64& rng, const HmcRanges& r) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  auto in = [&](double lo, double hi) { return lo + (hi - lo) * u(rng); };
  const JointLayout& h = *hmcLayout();
  Eigen::Matrix<double, 14, 1> s;
  for (int k = 0; k < 3; ++k) s[h.at("tBT").offset + k] = in(-3000, 3000);
  const int bt = h.at("BT").offset;
  s[bt + 0] = in(-M_PI / 4, M_PI / 4);  // lean forward/back
  s[bt + 1] = in(-M_PI, M_PI);          // heading: anything
  s[bt + 2] = in(-M_PI / 4, M_PI / 4);  // lean sideways
  for (const char* j : {"LS", "RS"})
    for (int k = 0; k < 3; ++k) {
      const int i = h.at(j).offset + k;
      s[i] = in(r[i].lo, r[i].hi);
    }
  s[h.at("LE").offset] = in(0, 160 * kDeg);
  s[h.at("RE").offset] = in(0, 160 * kDeg);
  return s;
}

}  // namespace

TEST(F1Hmc, IsTheSeedsZeroFill) {
  Eigen::Matrix<double, 14, 1> hmc;
  for (int i = 0; i < 14; ++i) hmc[i] = i + 1;  // 1..14
  Eigen::Matrix<double, 52, 1> mmm;
  mmm.setConstant(-99);
  hmcToMmm(hmc.data(), mmm.data());
  // (tBT θBT 0₁₅ θLS θLE 0₆ θRS θRE 0₁₇)
  Eigen::Matrix<double, 52, 1> expected = Eigen::Matrix<double, 52, 1>::Zero();
  for (int i = 0; i < 6; ++i) expected[i] = i + 1;
  for (int i = 0; i < 4; ++i) expected[21 + i] = 7 + i;  // θLS (3) and θLE
  for (int i = 0; i < 4; ++i) expected[31 + i] = 11 + i; // θRS (3) and θRE
  EXPECT_EQ(mmm, expected);
  // The same offsets by name.
  const JointLayout& m = *mmmLayout();
  EXPECT_EQ(m.at("LS").offset, 21);
  EXPECT_EQ(m.at("LE").offset, 24);
  EXPECT_EQ(m.at("RS").offset, 31);
  EXPECT_EQ(m.at("RE").offset, 34);
}

TEST(F1Hmc, F1ThenProjectionIsIdentityOnHmcConfigurations) {
  std::mt19937_64 rng(14);
  const HmcRanges ranges = shoulderRanges();
  double worst = 0;
  for (int n = 0; n < 10000; ++n) {
    const Eigen::Matrix<double, 14, 1> hmc = randomHmc(rng, ranges);
    Eigen::Matrix<double, 52, 1> mmm;
    Eigen::Matrix<double, 14, 1> back;
    hmcToMmm(hmc.data(), mmm.data());
    mmmToHmc(mmm.data(), back.data(), ranges, nullptr);
    worst = std::max(worst, (back - hmc).tail(11).cwiseAbs().maxCoeff());
    ASSERT_LT((back - hmc).head(3).cwiseAbs().maxCoeff(), 1e-12);
    ASSERT_LT((back - hmc).tail(11).cwiseAbs().maxCoeff(), 1e-12) << "frame " << n;
  }
  std::printf("f1 then projection: worst angle deviation %.3g rad\n", worst);
}

TEST(F1Hmc, ProjectionFollowsAContinuousMotionThroughSeveralTurns) {
  // Heading turns 3 times; the shoulders sweep through their whole range: continuity keeps the
  // branch and unwraps, so f1 then projection is the identity along the whole motion.
  const HmcRanges ranges = shoulderRanges();
  const int n = 2000;
  Motion hmc(hmcLayout(), n);
  for (int f = 0; f < n; ++f) {
    const double t = f / double(n - 1);
    hmc.timestamps_ms[f] = 10.0 * f;
    auto row = hmc.frames.row(f);
    row[0] = 1000 * t;
    row[3] = 0.3 * std::sin(7 * t);
    row[4] = 6 * M_PI * t - 0.9 * M_PI;  // (a start at exactly ±π would be ambiguous)
    row[5] = 0.2 * std::cos(5 * t);
    row[6] = -60 * kDeg + 240 * kDeg * t;  // LS x beyond 180°
    row[7] = 50 * kDeg * std::sin(9 * t);
    row[8] = 80 * kDeg + 70 * kDeg * std::sin(4 * t);
    row[9] = 80 * kDeg;
    row[10] = 10 * kDeg;
    row[11] = -30 * kDeg;
    row[12] = -80 * kDeg;
    row[13] = 1.0;
  }
  const Motion back = mmmToHmc(hmcToMmm(hmc), ranges);
  EXPECT_EQ(back.timestamps_ms, hmc.timestamps_ms);
  EXPECT_LT((back.frames - hmc.frames).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(F1Hmc, ProjectionKeepsEffectiveTorsoAndShoulderRotations) {
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-0.8, 0.8);
  const JointLayout& m = *mmmLayout();
  const HmcRanges ranges = shoulderRanges();
  auto R = [&](const Eigen::Matrix<double, 52, 1>& q, const char* j) { return composeEuler(kXZY, q.segment<3>(m.at(j).offset)); };
  for (int n = 0; n < 1000; ++n) {
    Eigen::Matrix<double, 52, 1> mmm;
    for (int i = 0; i < 52; ++i) mmm[i] = u(rng);
    Eigen::Matrix<double, 14, 1> hmc;
    mmmToHmc(mmm.data(), hmc.data(), ranges, nullptr);
    const Eigen::Matrix3d torso = R(mmm, "RT") * R(mmm, "P") * R(mmm, "VT6");
    EXPECT_LT((composeEuler(kXZY, hmc.segment<3>(3)) - torso).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((composeEuler(kXZY, hmc.segment<3>(6)) - R(mmm, "LSC") * R(mmm, "LS")).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_LT((composeEuler(kXZY, hmc.segment<3>(10)) - R(mmm, "RSC") * R(mmm, "RS")).cwiseAbs().maxCoeff(), 1e-13);
    EXPECT_EQ(hmc[9], mmm[m.at("LE").offset]);
    EXPECT_EQ(hmc[13], mmm[m.at("RE").offset]);
    EXPECT_EQ(hmc.head(3), mmm.head(3));
  }
}

TEST(F1Hmc, RejectsTheWrongLayout) {
  EXPECT_THROW(hmcToMmm(Motion(mmmLayout(), 1)), std::invalid_argument);
  EXPECT_THROW(mmmToHmc(Motion(hmcLayout(), 1), HmcRanges{}), std::invalid_argument);
}

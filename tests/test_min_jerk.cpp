// Minimum-jerk synthesis (core) and scenario keyframes by name: profile, rest at keyframes, held
// values, peaks, errors.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "mmmsim/core/error.hpp"
#include "mmmsim/scenarios/min_jerk.hpp"

using namespace mmmsim;
using namespace mmmsim::scenarios;

TEST(MinJerk, Profile) {
  EXPECT_DOUBLE_EQ(minJerk(-1), 0);
  EXPECT_DOUBLE_EQ(minJerk(0), 0);
  EXPECT_DOUBLE_EQ(minJerk(0.5), 0.5);
  EXPECT_DOUBLE_EQ(minJerk(1), 1);
  EXPECT_DOUBLE_EQ(minJerk(2), 1);
  EXPECT_NEAR(minJerk(0.25), 10 * 0.015625 - 15 * 0.00390625 + 6 * 0.0009765625, 1e-15);
}

TEST(MinJerk, KeyframesAreHitAtRestAndHeldValuesStay) {
  const LayoutPtr layout = hingeLayout("t", {"a", "b"}, {JointKind::Rotation, JointKind::Translation});
  const std::vector<NamedKeyframe> kfs{{0, {{"a", 0.0}}}, {1000, {{"a", 1.0}, {"b", 50.0}}}, {1500, {{"b", -50.0}}}};
  const Motion m = synthesizeKeyframes(layout, kfs, 100);
  ASSERT_EQ(m.frameCount(), 151);
  EXPECT_DOUBLE_EQ(m.timestamps_ms.back(), 1500);
  EXPECT_DOUBLE_EQ(m.frames(100, 0), 1.0);
  EXPECT_DOUBLE_EQ(m.frames(100, 1), 50.0);
  EXPECT_DOUBLE_EQ(m.frames(150, 0), 1.0);  // a held during the last segment
  EXPECT_DOUBLE_EQ(m.frames(150, 1), -50.0);
  EXPECT_DOUBLE_EQ(m.frames(50, 0), 0.5);
  // Zero velocity at keyframes: the first step out of a keyframe is tiny (~10 s³).
  EXPECT_LT(std::abs(m.frames(1, 0) - m.frames(0, 0)), 2e-5);
  EXPECT_LT(std::abs(m.frames(101, 1) - m.frames(100, 1)), 0.01);
  // Peak velocity 1.875 Δq / T = 1.875 rad/s in segment one.
  double peak = 0;
  for (int k = 1; k <= 100; ++k) peak = std::max(peak, (m.frames(k, 0) - m.frames(k - 1, 0)) / 0.01);
  EXPECT_NEAR(peak, 1.875, 0.01);
}

TEST(MinJerk, LastKeyframeIsAlwaysASample) {
  const LayoutPtr layout = hingeLayout("t", {"a"}, {JointKind::Rotation});
  const Motion m = synthesizeKeyframes(layout, {{0, {}}, {1005, {{"a", 1.0}}}}, 100);
  ASSERT_EQ(m.frameCount(), 102);
  EXPECT_DOUBLE_EQ(m.timestamps_ms[100], 1000);
  EXPECT_DOUBLE_EQ(m.timestamps_ms[101], 1005);
  EXPECT_DOUBLE_EQ(m.frames(101, 0), 1.0);
  const Motion single = synthesizeKeyframes(layout, {{20, {{"a", 0.3}}}}, 100);
  ASSERT_EQ(single.frameCount(), 1);
  EXPECT_DOUBLE_EQ(single.frames(0, 0), 0.3);
}

TEST(MinJerk, BadKeyframesAreInputErrors) {
  const LayoutPtr layout = hingeLayout("t", {"a"}, {JointKind::Rotation});
  EXPECT_THROW(synthesizeKeyframes(layout, {}, 100), InputError);
  EXPECT_THROW(synthesizeKeyframes(layout, {{0, {}}, {0, {}}}, 100), InputError);
  EXPECT_THROW(synthesizeKeyframes(layout, {{0, {{"zz", 1.0}}}}, 100), InputError);
  EXPECT_THROW(synthesizeKeyframes(layout, {{0, {}}}, 0), InputError);
  EXPECT_THROW(synthesizeKeyframes(layout, {{0, {{"a", NAN}}}}, 100), InputError);
}

TEST(MinJerk, CoreSynthesisHitsEveryKeyframeExactlyAndHoldsOutside) {
  const LayoutPtr layout = hingeLayout("t", {"a", "b"}, {JointKind::Rotation, JointKind::Translation});
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> value(-3, 3);
  for (int trial = 0; trial < 50; ++trial) {
    std::vector<Keyframe> kfs;
    double t = 10.0 * trial;
    for (int k = 0; k < 5; ++k) {
      kfs.push_back({t, Eigen::Vector2d(value(rng), 100 * value(rng))});
      t += 10.0 * (1 + static_cast<int>(rng() % 20));
    }
    std::vector<double> times;
    times.push_back(kfs.front().t_ms - 5);
    for (const Keyframe& k : kfs) times.push_back(k.t_ms);
    times.push_back(kfs.back().t_ms + 5);
    std::sort(times.begin(), times.end());
    const Motion m = synthesizeMinJerk(layout, kfs, times);
    ASSERT_EQ(m.frameCount(), static_cast<int>(times.size()));
    // Every keyframe but the last exactly; the last is a + (b − a) of the last segment.
    for (size_t k = 0; k + 1 < kfs.size(); ++k) {
      EXPECT_EQ(m.frames(static_cast<Eigen::Index>(k + 1), 0), kfs[k].q[0]) << "trial " << trial << " keyframe " << k;
      EXPECT_EQ(m.frames(static_cast<Eigen::Index>(k + 1), 1), kfs[k].q[1]);
    }
    EXPECT_NEAR(m.frames(static_cast<Eigen::Index>(kfs.size()), 0), kfs.back().q[0], 1e-14);
    EXPECT_EQ(m.frames(0, 0), kfs.front().q[0]);
    EXPECT_NEAR(m.frames(m.frameCount() - 1, 1), kfs.back().q[1], 1e-12);
  }
}

TEST(MinJerk, SampleGridsEndAtTheLastKeyframeOrOnTheGrid) {
  EXPECT_EQ(sampleTimes(0, 1005, 100, LastSample::LastKeyframe).size(), 102u);
  EXPECT_EQ(sampleTimes(0, 1005, 100, LastSample::LastKeyframe).back(), 1005);
  EXPECT_EQ(sampleTimes(0, 1005, 100, LastSample::OnGrid).size(), 101u);
  EXPECT_EQ(sampleTimes(0, 1005, 100, LastSample::OnGrid).back(), 1000);
  EXPECT_EQ(sampleTimes(0, 1000, 30, LastSample::OnGrid).size(), 31u);
  EXPECT_EQ(sampleTimes(20, 20, 30, LastSample::OnGrid).size(), 1u);
  EXPECT_THROW(sampleTimes(0, 10, 0, LastSample::OnGrid), std::invalid_argument);
  const LayoutPtr layout = hingeLayout("t", {"a"}, {JointKind::Rotation});
  EXPECT_THROW(synthesizeMinJerk(layout, {}, 100, LastSample::OnGrid), std::invalid_argument);
  EXPECT_THROW(synthesizeMinJerk(layout, {{0, Eigen::VectorXd::Zero(2)}}, 100, LastSample::OnGrid), std::invalid_argument);
  EXPECT_THROW(synthesizeMinJerk(layout, {{0, Eigen::VectorXd::Zero(1)}, {0, Eigen::VectorXd::Zero(1)}}, 100, LastSample::OnGrid),
               std::invalid_argument);
}

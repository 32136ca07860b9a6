// Minimum-jerk synthesis: profile, rest at keyframes, held values, peaks, errors.
#include <gtest/gtest.h>

#include <cmath>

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
  const std::vector<Keyframe> kfs{{0, {{"a", 0.0}}}, {1000, {{"a", 1.0}, {"b", 50.0}}}, {1500, {{"b", -50.0}}}};
  const Motion m = synthesizeMinJerk(layout, kfs, 100);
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
  const Motion m = synthesizeMinJerk(layout, {{0, {}}, {1005, {{"a", 1.0}}}}, 100);
  ASSERT_EQ(m.frameCount(), 102);
  EXPECT_DOUBLE_EQ(m.timestamps_ms[100], 1000);
  EXPECT_DOUBLE_EQ(m.timestamps_ms[101], 1005);
  EXPECT_DOUBLE_EQ(m.frames(101, 0), 1.0);
  const Motion single = synthesizeMinJerk(layout, {{20, {{"a", 0.3}}}}, 100);
  ASSERT_EQ(single.frameCount(), 1);
  EXPECT_DOUBLE_EQ(single.frames(0, 0), 0.3);
}

TEST(MinJerk, BadKeyframesAreInputErrors) {
  const LayoutPtr layout = hingeLayout("t", {"a"}, {JointKind::Rotation});
  EXPECT_THROW(synthesizeMinJerk(layout, {}, 100), InputError);
  EXPECT_THROW(synthesizeMinJerk(layout, {{0, {}}, {0, {}}}, 100), InputError);
  EXPECT_THROW(synthesizeMinJerk(layout, {{0, {{"zz", 1.0}}}}, 100), InputError);
  EXPECT_THROW(synthesizeMinJerk(layout, {{0, {}}}, 0), InputError);
  EXPECT_THROW(synthesizeMinJerk(layout, {{0, {{"a", NAN}}}}, 100), InputError);
}

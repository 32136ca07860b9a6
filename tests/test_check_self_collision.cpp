// SelfCollisionCheck: at frames, between frames (no tunnelling), clearance, world contacts,
// non-finite frames, geom pairs, merging, checked-state count.
#include <gtest/gtest.h>

#include <numbers>

#include "check_fixtures.hpp"
#include "mmmsim/validate/self_collision_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

namespace {
constexpr double kPostYaw = std::numbers::pi / 2;

std::string pairOf(const CheckSetup& s, const Violation& v) {
  return geomName(s.mj(), v.geom_a) + "|" + geomName(s.mj(), v.geom_b);
}
}  // namespace

TEST(SelfCollisionCheck, GentleMotionIsClearAndCountsStates) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(300));
  const CheckResult r = s.runOne<SelfCollisionCheck>();
  EXPECT_TRUE(r.pass) << (r.violations.empty() ? "" : pairOf(s, r.violations[0]));
  // 0.8 rad amplitude at 0.5 rad/s, 100 Hz: no step exceeds 0.02 rad, so one state per frame.
  EXPECT_EQ(r.checked_states, 300);
}

TEST(SelfCollisionCheck, CollisionAtFramesMergesPerPair) {
  Motion m = test::gentleSwing(100);
  for (int k = 50; k <= 53; ++k) m.frames(k, 0) = kPostYaw + 0.02 * (k - 51), m.frames(k, 1) = 0;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.options.check_between_frames = false;
  const CheckResult r = s.runOne<SelfCollisionCheck>();
  ASSERT_FALSE(r.pass);
  ASSERT_GE(r.violations.size(), 1u);
  const Violation* arm = nullptr;
  for (const Violation& v : r.violations)
    if (pairOf(s, v) == "post|arm") arm = &v;
  ASSERT_NE(arm, nullptr);
  EXPECT_EQ(arm->code, ReasonCode::SelfCollision);
  EXPECT_EQ(arm->frame_first, 50);
  EXPECT_EQ(arm->frame_last, 53);
  EXPECT_EQ(arm->frame_worst, 51);  // straight through the post's centre: deepest
  EXPECT_LT(arm->value, -60.0);     // 50 mm post + 20 mm capsule radius, centred: −70 mm
  EXPECT_DOUBLE_EQ(arm->limit, 0.0);
  EXPECT_FALSE(arm->between_frames);
}

TEST(SelfCollisionCheck, CollisionOnlyBetweenFramesIsFound) {
  // Frames 30 and 31 are 0.3 rad either side of the post: both clear, the sweep is not.
  Motion m = test::gentleSwing(60);
  for (int k = 0; k < 60; ++k) m.frames(k, 0) = k <= 30 ? kPostYaw - 0.3 : kPostYaw + 0.3, m.frames(k, 1) = 0;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.options.check_between_frames = false;
  EXPECT_TRUE(s.runOne<SelfCollisionCheck>().pass) << "the frames themselves must be clear";
  s.options.check_between_frames = true;
  const CheckResult r = s.runOne<SelfCollisionCheck>();
  ASSERT_FALSE(r.pass);
  for (const Violation& v : r.violations) {
    EXPECT_EQ(v.frame_first, 30);
    EXPECT_EQ(v.frame_last, 31);
    EXPECT_TRUE(v.between_frames);
    EXPECT_GT(v.worst_fraction, 0.0);
    EXPECT_LT(v.worst_fraction, 1.0);
  }
  // 0.6 rad in steps of at most 0.02 rad: 30 parts, 29 states between the two frames.
  EXPECT_EQ(r.checked_states, 60 + 29);
}

TEST(SelfCollisionCheck, ClearanceFlagsNearMisses) {
  // Arm 0.2 rad from the post: centre distance 0.5·sin 0.2 ≈ 99 mm, surfaces ≈ 29 mm apart.
  Motion m = test::gentleSwing(20);
  for (int k = 0; k < 20; ++k) m.frames(k, 0) = kPostYaw - 0.2, m.frames(k, 1) = 0;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  EXPECT_TRUE(s.runOne<SelfCollisionCheck>().pass);
  s.options.clearance_mm = 20;
  EXPECT_TRUE(s.runOne<SelfCollisionCheck>().pass);
  s.options.clearance_mm = 40;
  const CheckResult r = s.runOne<SelfCollisionCheck>();
  const Violation* arm = nullptr;
  for (const Violation& v : r.violations)
    if (pairOf(s, v) == "post|arm") arm = &v;
  ASSERT_NE(arm, nullptr);
  EXPECT_NEAR(arm->value, 0.5 * std::sin(0.2) * 1000 - 70, 1.5);
  EXPECT_DOUBLE_EQ(arm->limit, 40);
  EXPECT_EQ(arm->frame_first, 0);
  EXPECT_EQ(arm->frame_last, 19);
  // The arm also passes 30 mm above the pillar: within 40 mm, not within 20 mm.
  bool pillar = false;
  for (const Violation& v : r.violations) pillar |= pairOf(s, v) == "pillar|arm";
  EXPECT_TRUE(pillar);
}

TEST(SelfCollisionCheck, FloorContactsAreNotSelfCollisions) {
  // The model sits the cart 0.5 m up; a model with the cart on the floor still passes.
  std::string xml = test::kSwingMjcf;
  xml.replace(xml.find("0 -1.5 0.5"), 10, "0 -1.5 0.05");
  Motion m = test::gentleSwing(20);
  CheckSetup s(test::compileMjcf(xml), m);
  EXPECT_TRUE(s.runOne<SelfCollisionCheck>().pass);
}

TEST(SelfCollisionCheck, NonFiniteFramesAreSkippedNotCleared) {
  Motion m = test::gentleSwing(20);
  m.frames(7, 0) = std::numeric_limits<double>::quiet_NaN();
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runOne<SelfCollisionCheck>();
  EXPECT_TRUE(r.pass);  // alone it finds nothing …
  EXPECT_EQ(r.checked_states, 19);
  EXPECT_FALSE(s.runAll().pass);  // … but the composed check fails (NONFINITE)
}

TEST(SelfCollisionCheck, DisabledContactsInTheModelAreReEnabled) {
  std::string xml = test::kSwingMjcf;
  xml.replace(xml.find("<worldbody>"), 11, "<option><flag contact=\"disable\"/></option><worldbody>");
  Motion m = test::gentleSwing(10);
  for (int k = 0; k < 10; ++k) m.frames(k, 0) = kPostYaw;
  CheckSetup s(test::compileMjcf(xml), m);
  EXPECT_FALSE(s.runOne<SelfCollisionCheck>().pass);
}

TEST(SelfCollisionCheck, ExcludedPairsAreNotReported) {
  std::string xml = test::kSwingMjcf;
  xml.replace(xml.find("</mujoco>"), 9, "<contact><exclude body1=\"torso\" body2=\"arm\"/><exclude body1=\"torso\" body2=\"forearm\"/></contact></mujoco>");
  Motion m = test::gentleSwing(10);
  for (int k = 0; k < 10; ++k) m.frames(k, 0) = kPostYaw;
  CheckSetup s(test::compileMjcf(xml), m);
  EXPECT_TRUE(s.runOne<SelfCollisionCheck>().pass);
}

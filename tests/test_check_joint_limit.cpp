// JointLimitCheck: margins, merging of consecutive frames, worst value, slides in mm.
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/validate/joint_limit_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(JointLimitCheck, GentleMotionPasses) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing());
  const CheckResult r = s.runOne<JointLimitCheck>();
  EXPECT_TRUE(r.pass);
  EXPECT_TRUE(r.violations.empty());
}

TEST(JointLimitCheck, ConsecutiveFramesMergeWithWorstValue) {
  Motion m = test::gentleSwing(100);
  // elbow limit is 2 rad: frames 40..44 over it (worst at 42), 60 inside the margin only.
  const double over[] = {1.999, 2.01, 2.05, 2.02, 1.996};
  for (int i = 0; i < 5; ++i) m.frames(40 + i, 1) = over[i];
  m.frames(60, 1) = -1.997;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runOne<JointLimitCheck>();
  ASSERT_FALSE(r.pass);
  ASSERT_EQ(r.violations.size(), 2u);
  const Violation& a = r.violations[0];
  EXPECT_EQ(a.code, ReasonCode::JointLimit);
  EXPECT_EQ(a.frame_first, 40);
  EXPECT_EQ(a.frame_last, 44);
  EXPECT_EQ(a.frame_worst, 42);
  EXPECT_EQ(s.trajectory.joints[a.joint].name, "elbow");
  EXPECT_DOUBLE_EQ(a.value, 2.05);
  EXPECT_DOUBLE_EQ(a.limit, 2.0 - 0.005);
  const Violation& b = r.violations[1];
  EXPECT_EQ(b.frame_first, 60);
  EXPECT_EQ(b.frame_last, 60);
  EXPECT_DOUBLE_EQ(b.limit, -2.0 + 0.005);
  EXPECT_EQ(r.count(ReasonCode::JointLimit), 2);
}

TEST(JointLimitCheck, MarginIsAnOptionAndPerJointOverride) {
  Motion m = test::gentleSwing(50);
  m.frames(10, 1) = 1.99;  // inside a 0.005 margin, outside a 0.02 margin
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  EXPECT_TRUE(s.runOne<JointLimitCheck>().pass);
  s.options.limit_margin_rad = 0.02;
  EXPECT_FALSE(s.runOne<JointLimitCheck>().pass);
  s.options.limit_margin_rad = 0.005;
  s.limits.joint[1].margin = 0.0;
  EXPECT_TRUE(s.runOne<JointLimitCheck>().pass);
  s.limits.joint[1].margin = 0.05;
  EXPECT_FALSE(s.runOne<JointLimitCheck>().pass);
}

TEST(JointLimitCheck, SlideValuesReportedInMillimetres) {
  Motion m = test::gentleSwing(50);
  m.frames(20, 2) = 520;  // slide range ±0.5 m
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runOne<JointLimitCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(s.trajectory.joints[r.violations[0].joint].name, "slide");
  EXPECT_NEAR(r.violations[0].value, 520, 1e-9);
  EXPECT_NEAR(r.violations[0].limit, 495, 1e-9);  // 0.5 m − 0.005 "rad" read as metres
}

TEST(JointLimitCheck, UnlimitedJointIsSkipped) {
  Motion m = test::gentleSwing(20);
  m.frames(5, 0) = 100;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.limits.joint[0].lo = -kUnlimited;
  s.limits.joint[0].hi = kUnlimited;
  EXPECT_TRUE(s.runOne<JointLimitCheck>().pass);
}

// JumpCheck: |Δq| per frame pair against the jump threshold, independent of timestamps.
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/validate/jump_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(JumpCheck, StepAboveThreshold) {
  Motion m = test::gentleSwing(50);
  for (int k = 25; k < 50; ++k) m.frames(k, 1) += 0.6;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runOne<JumpCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].code, ReasonCode::Jump);
  EXPECT_EQ(r.violations[0].frame_first, 24);
  EXPECT_EQ(r.violations[0].frame_last, 25);
  EXPECT_NEAR(r.violations[0].value, 0.6, 0.01);
  EXPECT_DOUBLE_EQ(r.violations[0].limit, 0.5);
  s.options.jump_rad = 0.7;
  EXPECT_TRUE(s.runOne<JumpCheck>().pass);
}

TEST(JumpCheck, SlowRateIsNoExcuse) {
  // 0.45 rad per step at 1 Hz is slow but still a jump with a 0.4 rad threshold.
  Motion m = test::makeMotion(test::swingLayout(), 5, 1, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) { q[0] = 0.45 * k; });
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.options.jump_rad = 0.4;
  const CheckResult r = s.runOne<JumpCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].frame_first, 0);
  EXPECT_EQ(r.violations[0].frame_last, 4);
}

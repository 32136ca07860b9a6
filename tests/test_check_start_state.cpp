// StartStateCheck: first frame against the robot's current state.
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/validate/start_state_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(StartStateCheck, OnlyWhenAStateIsGiven) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(10));
  EXPECT_TRUE(s.runOne<StartStateCheck>().pass);
}

TEST(StartStateCheck, ToleranceAndUnits) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(10));  // frame 0 is all zero
  s.options.start_state = Eigen::Vector3d(0.005, -0.02, 0.0);
  CheckResult r = s.runOne<StartStateCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].code, ReasonCode::StartState);
  EXPECT_EQ(s.trajectory.joints[r.violations[0].joint].name, "elbow");
  EXPECT_NEAR(r.violations[0].value, 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(r.violations[0].limit, 0.01);
  EXPECT_EQ(r.violations[0].frame_first, 0);
  EXPECT_EQ(r.violations[0].frame_last, 0);
  s.options.start_state = Eigen::Vector3d(0, 0, 0.03);  // 30 mm off on the slide
  r = s.runOne<StartStateCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_NEAR(r.violations[0].value, 30, 1e-9);
  EXPECT_NEAR(r.violations[0].limit, 10, 1e-9);
  s.options.start_tolerance_rad = 0.05;
  EXPECT_TRUE(s.runOne<StartStateCheck>().pass);
}

TEST(StartStateCheck, WrongSizeIsACheckError) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(10));
  s.options.start_state = Eigen::Vector2d(0, 0);
  const CheckResult r = s.runOne<StartStateCheck>();
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.count(ReasonCode::CheckError), 1);
}

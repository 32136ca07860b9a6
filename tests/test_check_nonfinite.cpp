// NonFiniteCheck and fail-closed behaviour: NaN/Inf anywhere fails the whole check.
#include <gtest/gtest.h>

#include <limits>

#include "check_fixtures.hpp"
#include "mmmsim/validate/nonfinite_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(NonFiniteCheck, NanAndInfInPositionsAndTimestamps) {
  Motion m = test::gentleSwing(30);
  m.frames(3, 1) = std::numeric_limits<double>::quiet_NaN();
  m.frames(4, 1) = std::numeric_limits<double>::infinity();
  m.frames(10, 2) = -std::numeric_limits<double>::infinity();
  m.timestamps_ms[20] = std::numeric_limits<double>::quiet_NaN();
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runOne<NonFiniteCheck>();
  ASSERT_EQ(r.violations.size(), 3u);
  EXPECT_EQ(r.violations[0].frame_first, 3);
  EXPECT_EQ(r.violations[0].frame_last, 4);
  EXPECT_STREQ(r.violations[0].detail, "position");
  EXPECT_EQ(s.trajectory.joints[r.violations[0].joint].name, "elbow");
  EXPECT_EQ(r.violations[1].frame_first, 10);
  EXPECT_EQ(r.violations[2].frame_first, 20);
  EXPECT_STREQ(r.violations[2].detail, "timestamp");
  EXPECT_EQ(r.violations[2].joint, -1);
}

TEST(NonFiniteCheck, EveryCheckSurvivesNanAndTheVerdictIsFail) {
  Motion m = test::gentleSwing(30);
  for (int j = 0; j < 3; ++j) m.frames(15, j) = std::numeric_limits<double>::quiet_NaN();
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  for (JointLimit& l : s.limits.joint) l.velocity = 1, l.acceleration = 10;
  s.options.start_state = Eigen::VectorXd::Zero(3);
  const CheckResult r = s.runAll();
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.count(ReasonCode::NonFinite), 3);
  EXPECT_EQ(r.count(ReasonCode::CheckError), 0);
}

TEST(NonFiniteCheck, NanStartStateCannotBeMet) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(5));
  s.options.start_state = Eigen::VectorXd::Constant(3, std::numeric_limits<double>::quiet_NaN());
  const CheckResult r = s.runAll();
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.count(ReasonCode::StartState), 3);
}

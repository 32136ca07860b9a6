// AccelerationCheck: second differences on frames [k−1, k+1].
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/validate/acceleration_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(AccelerationCheck, ConstantAccelerationAgainstLimit) {
  // q = ½·a·t² with a = 4 rad/s² for frames 0..30, then constant velocity.
  Motion m = test::makeMotion(test::swingLayout(), 60, 100, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) {
    const double t = std::min(k, 30) / 100.0, extra = std::max(0, k - 30) / 100.0;
    q[1] = 0.5 * 4 * t * t + 4 * 0.3 * extra;
  });
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.limits.joint[1].acceleration = 5;
  EXPECT_TRUE(s.runOne<AccelerationCheck>().pass);
  s.limits.joint[1].acceleration = 3;
  const CheckResult r = s.runOne<AccelerationCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  const Violation& v = r.violations[0];
  EXPECT_EQ(v.code, ReasonCode::AccelerationLimit);
  EXPECT_EQ(v.frame_first, 0);
  EXPECT_EQ(v.frame_last, 30);  // centred differences at k = 1..29
  EXPECT_NEAR(v.value, 4, 1e-6);
  EXPECT_DOUBLE_EQ(v.limit, 3);
}

TEST(AccelerationCheck, SingleKinkIsReportedAroundItsFrame) {
  // Velocity switches from 0 to 0.5 rad/s at frame 20: Δv / Δt = 50 rad/s² at frame 20.
  Motion m = test::makeMotion(test::swingLayout(), 40, 100, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) {
    q[0] = 0.005 * std::max(0, k - 20);
  });
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  for (JointLimit& l : s.limits.joint) l.acceleration = 10;
  const CheckResult r = s.runOne<AccelerationCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].frame_first, 19);
  EXPECT_EQ(r.violations[0].frame_last, 21);
  EXPECT_EQ(r.violations[0].frame_worst, 20);
  EXPECT_NEAR(r.violations[0].value, 50, 1e-6);
}

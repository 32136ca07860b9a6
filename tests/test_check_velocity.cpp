// VelocityCheck: finite differences against per-joint limits, frame pairs, dt ≤ 0 skipped.
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/validate/velocity_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(VelocityCheck, ConstantSpeedAgainstLimit) {
  // yaw at 1.2 rad/s for frames 0..20 (100 Hz), then still.
  Motion m = test::makeMotion(test::swingLayout(), 40, 100, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) {
    q[0] = 0.012 * std::min(k, 20);
  });
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  EXPECT_TRUE(s.runOne<VelocityCheck>().pass) << "no limit set: unlimited";
  for (JointLimit& l : s.limits.joint) l.velocity = 1.0;
  const CheckResult r = s.runOne<VelocityCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  const Violation& v = r.violations[0];
  EXPECT_EQ(v.code, ReasonCode::VelocityLimit);
  EXPECT_EQ(v.frame_first, 0);
  EXPECT_EQ(v.frame_last, 20);
  EXPECT_NEAR(v.value, 1.2, 1e-9);
  EXPECT_DOUBLE_EQ(v.limit, 1.0);
  EXPECT_EQ(s.trajectory.joints[v.joint].name, "yaw");
  s.limits.joint[0].velocity = 1.25;
  EXPECT_TRUE(s.runOne<VelocityCheck>().pass);
}

TEST(VelocityCheck, SlideSpeedInMillimetresPerSecond) {
  Motion m = test::makeMotion(test::swingLayout(), 10, 100, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) { q[2] = 5.0 * k; });
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.limits.joint[2].velocity = 0.4;  // m/s; the cart moves 0.5 m/s
  const CheckResult r = s.runOne<VelocityCheck>();
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_NEAR(r.violations[0].value, 500, 1e-6);
  EXPECT_NEAR(r.violations[0].limit, 400, 1e-9);
}

TEST(VelocityCheck, UsesTheRealTimeStep) {
  // 0.012 rad per step is 1.2 rad/s at 100 Hz but 0.6 rad/s at 50 Hz.
  Motion m = test::makeMotion(test::swingLayout(), 10, 50, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) { q[0] = 0.012 * k; });
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.limits.joint[0].velocity = 1.0;
  EXPECT_TRUE(s.runOne<VelocityCheck>().pass);
}

TEST(VelocityCheck, RepeatedTimestampIsLeftToTimestampCheck) {
  Motion m = test::makeMotion(test::swingLayout(), 10, 100, [](int k, Eigen::Ref<Eigen::RowVectorXd> q) { q[0] = 0.001 * k; });
  m.timestamps_ms[5] = m.timestamps_ms[4];
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.limits.joint[0].velocity = 1.0;
  EXPECT_TRUE(s.runOne<VelocityCheck>().pass);
  const CheckResult all = s.runAll();
  EXPECT_EQ(all.count(ReasonCode::Timestamp), 2);  // repeated 4→5, then a 20 ms step 5→6
}

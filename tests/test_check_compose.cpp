// check(): composition, verdict, fail-closed on errors, merging log, worst offenders.
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/validate/violation_log.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(ViolationLog, MergesTouchingRangesPerSubjectOnly) {
  ViolationLog log;
  auto v = [](ReasonCode c, int joint, int first, int last, double excess) {
    Violation x;
    x.code = c;
    x.joint = joint;
    x.frame_first = x.frame_worst = first;
    x.frame_last = last;
    x.excess = x.value = excess;
    return x;
  };
  log.add(v(ReasonCode::Jump, 0, 3, 4, 1));
  log.add(v(ReasonCode::Jump, 1, 4, 5, 1));
  log.add(v(ReasonCode::Jump, 0, 4, 5, 3));
  log.add(v(ReasonCode::Jump, 0, 7, 8, 2));  // gap: frame 6 clean
  log.add(v(ReasonCode::VelocityLimit, 0, 5, 6, 1));
  const std::vector<Violation> out = log.finish();
  ASSERT_EQ(out.size(), 4u);
  EXPECT_EQ(out[0].joint, 0);
  EXPECT_EQ(out[0].frame_first, 3);
  EXPECT_EQ(out[0].frame_last, 5);
  EXPECT_EQ(out[0].frame_worst, 4);
  EXPECT_DOUBLE_EQ(out[0].value, 3);
  EXPECT_EQ(out[1].joint, 1);
  EXPECT_EQ(out[2].code, ReasonCode::VelocityLimit);
  EXPECT_EQ(out[3].frame_first, 7);
}

TEST(Check, CleanMotionPassesAllChecks) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(300));
  for (JointLimit& l : s.limits.joint) l.velocity = 1, l.acceleration = 10;
  s.options.start_state = Eigen::VectorXd::Zero(3);
  const CheckResult r = s.runAll();
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.frames, 300);
  EXPECT_EQ(r.checked_states, 300);
  for (ReasonCode c : kAllReasonCodes) EXPECT_EQ(r.count(c), 0) << codeName(c);
}

TEST(Check, ThrowingCheckIsAFailNotAPass) {
  struct Broken final : Check {
    ReasonCode code() const override { return ReasonCode::JointLimit; }
    void run(const CheckInput&, ViolationLog&) const override { throw std::runtime_error("boom"); }
  };
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(10));
  std::vector<std::unique_ptr<Check>> checks;
  checks.push_back(std::make_unique<Broken>());
  const CheckResult r = check(s.input(), checks);
  EXPECT_FALSE(r.pass);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_EQ(r.violations[0].code, ReasonCode::CheckError);
  EXPECT_NE(r.violations[0].message.find("JOINT_LIMIT check could not run: boom"), std::string::npos);
}

TEST(Check, EmptyOrInconsistentInputFails) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(10));
  s.trajectory.q.resize(0, 3);
  s.trajectory.timestamps_ms.clear();
  EXPECT_FALSE(s.runAll().pass);
  CheckSetup t(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(10));
  t.limits.joint.pop_back();
  const CheckResult r = t.runAll();
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.count(ReasonCode::CheckError), 1);
  const CheckInput nothing{};
  EXPECT_FALSE(check(nothing).pass);
}

TEST(Check, WorstOffendersRankedByRelativeExcess) {
  Motion m = test::gentleSwing(100);
  m.frames(10, 1) = 2.1;   // 0.105 over 1.995: 5 %
  m.frames(50, 1) = -2.5;  // 0.505 over: 25 %
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runAll();
  const auto worst = worstViolations(r, 1);
  ASSERT_EQ(worst.size(), 1u);
  EXPECT_EQ(worst[0]->code, ReasonCode::Jump);  // 2.5-ish rad jump over a 0.5 rad threshold
  EXPECT_GE(worstViolations(r, 100).size(), 4u);
}

TEST(Bind, UnknownJointAndBallJointAreInputErrors) {
  auto model = test::compileMjcf(test::kSwingMjcf);
  Motion m(hingeLayout("x", {"nope"}, {JointKind::Rotation}), 3);
  EXPECT_THROW(bindTrajectory(model, m), InputError);
  auto ball = test::compileMjcf(R"(<mujoco><worldbody><body><joint name="b" type="ball"/><geom size="0.1"/></body></worldbody></mujoco>)");
  Motion mb(hingeLayout("x", {"b"}, {JointKind::Rotation}), 3);
  EXPECT_THROW(bindTrajectory(ball, mb), InputError);
  EXPECT_THROW(layoutOfModel(*ball.get(), "ball"), InputError);
  const LayoutPtr l = layoutOfModel(*model.get(), "swing");
  ASSERT_EQ(l->dof(), 3);
  EXPECT_EQ(l->componentName(2), "slide");
  EXPECT_EQ(l->componentKind(2), JointKind::Translation);
}

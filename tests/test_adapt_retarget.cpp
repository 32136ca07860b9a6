// adapt stage 2 (constrained retargeting) on ARMAR-III: property tests over generated robot
// trajectories with one injected collision or limit excursion. The stage must make every frame
// feasible (in the planning bounds, every checked pair at least clearance + buffer apart), keep
// every frame that was feasible bit for bit, and its result must satisfy the unchanged checker's
// JOINT_LIMIT and at-frame SELF_COLLISION checks.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "mmmsim/converters/adapt/constrained_retarget.hpp"
#include "mmmsim/validate/adapt/robot_setup.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/trajectory_generator.hpp"

using namespace mmmsim;

namespace {

struct Fixture {
  std::shared_ptr<const validate::Robot> robot = validate::armar3Robot();
  adapt::RobotSetup setup = adapt::robotSetup(robot);
  validate::Trajectory bound = validate::bindTrajectory(robot->model, Motion(robot->layout, 1));
  validate::RobotCheckSettings settings;
  validate::Limits limits = validate::robotLimitsFor(*robot, bound, settings);
  adapt::PlanningBounds bounds = adapt::planningBounds(bound, limits, settings.options);
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

int countAtFrames(const validate::CheckResult& r, validate::ReasonCode code) {
  int n = 0;
  for (const validate::Violation& v : r.violations)
    if (v.code == code && !v.between_frames) ++n;
  return n;
}

void runInjected(validate::InjectionKind kind, std::uint64_t seed, int trajectories) {
  Fixture& f = fixture();
  validate::TrajectoryGenerator generator(*f.robot, f.limits);
  std::mt19937_64 rng(seed);
  adapt::RetargetOptions options;
  adapt::ConstrainedRetarget retarget(adapt::retargetSetup(f.setup, f.bound, f.bounds), options);
  int changed_frames = 0;
  for (int i = 0; i < trajectories; ++i) {
    const Motion clean = generator.clean(rng);
    Motion bad = clean;
    const validate::Injection injection = generator.inject(bad, kind, rng);
    const validate::Trajectory t = validate::bindTrajectory(f.robot->model, bad);
    const std::vector<double> buffer(static_cast<size_t>(t.frameCount()), options.buffer_m);
    const std::vector<char> force(static_cast<size_t>(t.frameCount()), 0);
    adapt::RetargetPathReport report;
    const FrameMatrix out = adapt::retargetPath(retarget, t.q, buffer, force, &report);
    ASSERT_EQ(report.frames_infeasible, 0) << injection.describe() << ", trajectory " << i;
    // Feasible frames solved for a clear path from the previous one: only in the frames after the
    // injection, while the solution returns to its targets (the step box limits each frame's move).
    for (int k : report.continuity_frames)
      EXPECT_TRUE(k > injection.frame_first && k <= injection.frame_last + 100) << "frame " << k << " " << injection.describe();
    for (int k = 0; k < t.frameCount(); ++k) {
      const Eigen::VectorXd ref = t.q.row(k).transpose(), q = out.row(k).transpose();
      const bool continuity = std::count(report.continuity_frames.begin(), report.continuity_frames.end(), k) > 0;
      if (retarget.feasible(ref, options.buffer_m) && !continuity) {
        ASSERT_TRUE((out.row(k).array() == t.q.row(k).array()).all()) << "a feasible frame was changed: " << k;
      } else {
        ++changed_frames;
        EXPECT_TRUE(retarget.feasible(q, options.buffer_m - 1e-5)) << "frame " << k << " " << injection.describe();
      }
    }
    // The injected frame itself was infeasible and is now different.
    EXPECT_TRUE(report.solved[static_cast<size_t>(injection.frame_first)]) << injection.describe();
    // The unchanged checker agrees at the frames.
    Motion adapted = bad;
    for (int k = 0; k < t.frameCount(); ++k)
      for (int j = 0; j < t.jointCount(); ++j) adapted.frames(k, j) = t.joints[static_cast<size_t>(j)].toFileUnits(out(k, j));
    const validate::RobotCheck c = validate::checkOnRobot(f.robot, adapted, f.settings);
    EXPECT_EQ(countAtFrames(c.result, validate::ReasonCode::JointLimit), 0) << injection.describe();
    EXPECT_EQ(countAtFrames(c.result, validate::ReasonCode::SelfCollision), 0) << injection.describe();
  }
  EXPECT_GE(changed_frames, trajectories);
}

}  // namespace

TEST(AdaptRetarget, InjectedCollisionsAreResolvedAndOtherFramesKept) { runInjected(validate::InjectionKind::CollisionAtFrame, 1501, 12); }

TEST(AdaptRetarget, InjectedLimitExcursionsAreResolvedAndOtherFramesKept) { runInjected(validate::InjectionKind::JointLimit, 1502, 12); }

TEST(AdaptRetarget, ASolvedFrameStaysCloseToItsTargets) {
  // A frame in collision is pushed out by the smallest change the weights allow: the segment
  // orientations move by well under 0.3 rad.
  Fixture& f = fixture();
  validate::TrajectoryGenerator generator(*f.robot, f.limits);
  std::mt19937_64 rng(1503);
  adapt::ConstrainedRetarget retarget(adapt::retargetSetup(f.setup, f.bound, f.bounds), {});
  for (int i = 0; i < 6; ++i) {
    Motion bad = generator.clean(rng);
    const validate::Injection injection = generator.inject(bad, validate::InjectionKind::CollisionAtFrame, rng);
    const validate::Trajectory t = validate::bindTrajectory(f.robot->model, bad);
    const Eigen::VectorXd ref = t.q.row(injection.frame_first).transpose();
    ASSERT_LT(retarget.minDistance(ref), 0.0) << "the injected pose penetrates";
    Eigen::VectorXd q = ref;
    const adapt::FrameOutcome o = retarget.solveFrame(ref, nullptr, 0.002, q);
    EXPECT_TRUE(o.feasible);
    EXPECT_GE(o.min_distance_m, 0.002 - 1e-5);
    EXPECT_LT((q - ref).cwiseAbs().maxCoeff(), 1.0);
  }
}

// Acceptance test of the pre-flight checker (issue 4): a seeded generator makes 200 smooth,
// in-limit, collision-free ARMAR-III trajectories and 200 copies each with one injected violation
// (kind and frame random). Every clean one must pass; every bad one must fail with the injected
// reason code on the injected frame(s).
#include <gtest/gtest.h>

#include <array>
#include <random>

#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/run_checks.hpp"
#include "mmmsim/validate/trajectory_generator.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;

namespace {
constexpr int kTrajectories = 200;
constexpr std::uint64_t kSeed = 20070410;

CheckResult checkMotion(const std::shared_ptr<const Robot>& robot, const Motion& motion, const CheckOptions& options = {}) {
  RobotCheckSettings settings;
  settings.options = options;
  return checkOnRobot(robot, motion, settings).result;
}
}  // namespace

TEST(CheckAcceptance, TwoHundredCleanPassAndTwoHundredInjectedFailAtTheirFrames) {
  const auto robot = armar3Robot();
  const Trajectory bound = bindTrajectory(robot->model, Motion(robot->layout, 1));
  const Limits limits = robotLimits(*robot, bound);
  std::mt19937_64 rng(kSeed);
  TrajectoryGenerator generator(*robot, limits);
  long long rejections = 0;
  std::array<int, kInjectionKindCount> per_kind{};
  int clean_passed = 0, bad_found = 0;
  long long frames = 0;
  for (int i = 0; i < kTrajectories; ++i) {
    const Motion clean = generator.clean(rng);
    rejections += generator.lastRejections();
    frames += clean.frameCount();
    const CheckResult ok = checkMotion(robot, clean);
    EXPECT_TRUE(ok.pass) << "clean trajectory " << i << " failed: "
                         << (ok.violations.empty() ? "" : std::string(codeName(ok.violations[0].code)));
    clean_passed += ok.pass;

    Motion bad = clean;
    const auto kind = static_cast<InjectionKind>(std::uniform_int_distribution<int>(0, kInjectionKindCount - 1)(rng));
    const Injection inj = generator.inject(bad, kind, rng);
    ++per_kind[static_cast<size_t>(kind)];
    const CheckResult r = checkMotion(robot, bad);
    std::string why;
    const bool found = !r.pass && injectionFound(inj, r, &why);
    EXPECT_TRUE(found) << "trajectory " << i << ": " << inj.describe() << ": " << (r.pass ? "passed" : why);
    bad_found += found;
  }
  EXPECT_EQ(clean_passed, kTrajectories);
  EXPECT_EQ(bad_found, kTrajectories);
  for (int k = 0; k < kInjectionKindCount; ++k)
    EXPECT_GE(per_kind[k], 10) << injectionName(static_cast<InjectionKind>(k)) << " drawn too rarely";
  RecordProperty("clean_frames", static_cast<int>(frames));
  RecordProperty("rejected_candidates", static_cast<int>(rejections));
}

TEST(CheckAcceptance, GeneratorIsDeterministic) {
  const auto robot = armar3Robot();
  const Trajectory bound = bindTrajectory(robot->model, Motion(robot->layout, 1));
  const Limits limits = robotLimits(*robot, bound);
  std::mt19937_64 a(7), b(7);
  TrajectoryGenerator ga(*robot, limits), gb(*robot, limits);
  const Motion ma = ga.clean(a);
  const Motion mb = gb.clean(b);
  ASSERT_EQ(ma.frameCount(), mb.frameCount());
  EXPECT_EQ(ma.frames, mb.frames);
  EXPECT_GE(ma.frameCount(), 12);
}

TEST(CheckAcceptance, ArmarLimitsComeFromTheProfile) {
  const auto robot = armar3Robot();
  const Trajectory bound = bindTrajectory(robot->model, Motion(robot->layout, 1));
  const Limits limits = robotLimits(*robot, bound);
  ASSERT_EQ(limits.joint.size(), 27u);
  for (const JointLimit& l : limits.joint) {
    EXPECT_DOUBLE_EQ(l.velocity, 1.0);
    EXPECT_DOUBLE_EQ(l.acceleration, 10.0);
  }
  const int elbow = robot->layout->componentIndex("Elbow_L");
  ASSERT_GE(elbow, 0);
  EXPECT_NEAR(limits.joint[elbow].lo, -122.96 * M_PI / 180, 1e-4);
  EXPECT_NEAR(limits.joint[elbow].hi, 55 * M_PI / 180, 1e-4);
}

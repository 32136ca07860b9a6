// Acceptance test of the pre-flight checker (issue 4): a seeded generator makes 200 smooth,
// in-limit, collision-free ARMAR-III trajectories and 200 copies each with one injected violation
// (kind and frame random). Every clean one must be clean by an independent criterion (limits and
// geom distances computed here, not by the checker) and pass the checker; every bad one must fail
// with the injected reason code on the injected frame(s).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/robot_profile.hpp"
#include "mmmsim/sim/model.hpp"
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

/// Closer than this (m) counts as a collision for the independent criterion: less than the
/// generator's 0.5 mm clearance, more than nothing.
constexpr double kIndependentClearance_m = 0.4e-3;

/// Whether a clean trajectory is clean by criteria that do not use the checker: computed here
/// from the trajectory and the limits (finite values, increasing timestamps, every frame inside
/// the range, first and second finite differences inside the velocity and acceleration limits),
/// and no two geoms that may touch (the model's own contact filter and excludes) closer than
/// kIndependentClearance_m at any frame or halfway between two, measured by mj_collision on a
/// copy of the model whose geom margins are that clearance. Empty when clean, else why not.
class IndependentCriterion {
 public:
  explicit IndependentCriterion(const Robot& robot)
      : copy_(robot.model, [](mjModel& m) {
          for (int g = 0; g < m.ngeom; ++g) m.geom_margin[g] = kIndependentClearance_m, m.geom_gap[g] = 0;
        }) {}

  std::string whyNotClean(const Trajectory& t, const Limits& limits) {
    const int n = t.jointCount(), frames = t.frameCount();
    for (int k = 0; k < frames; ++k) {
      if (!t.q.row(k).allFinite()) return "frame " + std::to_string(k) + " is not finite";
      if (k && !(t.timestamps_ms[k] > t.timestamps_ms[k - 1])) return "timestamps do not increase at frame " + std::to_string(k);
      for (int j = 0; j < n; ++j) {
        const JointLimit& l = limits.joint[j];
        const double q = t.q(k, j);
        if (q < l.lo || q > l.hi) return "frame " + std::to_string(k) + ": " + t.joints[j].name + " outside its range";
        if (k >= 1) {
          const double dt_s = (t.timestamps_ms[k] - t.timestamps_ms[k - 1]) * 1e-3;
          if (std::abs(q - t.q(k - 1, j)) / dt_s > l.velocity) return "frame " + std::to_string(k) + ": " + t.joints[j].name + " too fast";
        }
        if (k >= 2) {
          const double dt_s = (t.timestamps_ms[k] - t.timestamps_ms[k - 2]) * 0.5e-3;
          const double a = (t.q(k, j) - 2 * t.q(k - 1, j) + t.q(k - 2, j)) / (dt_s * dt_s);
          if (std::abs(a) > l.acceleration) return "frame " + std::to_string(k) + ": " + t.joints[j].name + " accelerates too hard";
        }
      }
    }
    std::vector<double> pose(static_cast<size_t>(n));
    for (int k = 0; k < frames; ++k)
      for (const double w : {0.0, 0.5}) {
        if (w > 0 && k + 1 == frames) continue;
        for (int j = 0; j < n; ++j) pose[static_cast<size_t>(j)] = (1 - w) * t.q(k, j) + (w > 0 ? w * t.q(k + 1, j) : 0.0);
        if (const std::string why = closest(t, pose); !why.empty()) return "frame " + std::to_string(k) + (w > 0 ? ".5" : "") + ": " + why;
      }
    return {};
  }

 private:
  /// The first contact closer than the clearance, as "geom a – geom b d mm".
  std::string closest(const Trajectory& t, const std::vector<double>& pose) {
    mjModel* m = copy_.model();
    mjData* d = copy_.data();
    for (size_t j = 0; j < pose.size(); ++j) d->qpos[t.joints[j].qpos_adr] = pose[j];
    mj_kinematics(m, d);
    mj_collision(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      if (con.dist >= kIndependentClearance_m) continue;
      const char* a = mj_id2name(m, mjOBJ_GEOM, con.geom1);
      const char* b = mj_id2name(m, mjOBJ_GEOM, con.geom2);
      return std::string(a ? a : "?") + " – " + (b ? b : "?") + " " + std::to_string(con.dist * 1e3) + " mm";
    }
    return {};
  }

  sim::ModelCopy copy_;
};
}  // namespace

TEST(CheckAcceptance, TwoHundredCleanPassAndTwoHundredInjectedFailAtTheirFrames) {
  const auto robot = armar3Robot();
  const Trajectory bound = bindTrajectory(robot->model, Motion(robot->layout, 1));
  const Limits limits = robotLimits(*robot, bound);
  std::mt19937_64 rng(kSeed);
  TrajectoryGenerator generator(*robot, limits);
  long long rejections = 0;
  std::array<int, kInjectionKindCount> per_kind{};
  int clean_passed = 0, clean_independent = 0, bad_found = 0;
  IndependentCriterion independent(*robot);
  long long frames = 0;
  for (int i = 0; i < kTrajectories; ++i) {
    const Motion clean = generator.clean(rng);
    rejections += generator.lastRejections();
    frames += clean.frameCount();
    // Clean by the independent criterion (not the checker, which the generator already asked).
    const std::string why_not = independent.whyNotClean(bindTrajectory(robot->model, clean), limits);
    EXPECT_EQ(why_not, "") << "clean trajectory " << i;
    clean_independent += why_not.empty();
    const CheckResult ok = checkMotion(robot, clean);
    EXPECT_TRUE(ok.pass) << "clean trajectory " << i << " failed: "
                         << (ok.violations.empty() ? "" : std::string(codeName(ok.violations[0].code)));
    clean_passed += ok.pass;

    Motion bad = clean;
    const auto kind = static_cast<InjectionKind>(std::uniform_int_distribution<int>(0, kInjectionKindCount - 1)(rng));
    const Injection inj = generator.inject(bad, kind, rng);
    ++per_kind[static_cast<size_t>(kind)];
    // The independent criterion can fail: it sees the injections it measures directly.
    if (kind == InjectionKind::JointLimit || kind == InjectionKind::Velocity || kind == InjectionKind::CollisionAtFrame) {
      EXPECT_NE(independent.whyNotClean(bindTrajectory(robot->model, bad), limits), "") << "trajectory " << i << ": " << inj.describe();
    }
    const CheckResult r = checkMotion(robot, bad);
    std::string why;
    const bool found = !r.pass && injectionFound(inj, r, &why);
    EXPECT_TRUE(found) << "trajectory " << i << ": " << inj.describe() << ": " << (r.pass ? "passed" : why);
    bad_found += found;
  }
  EXPECT_EQ(clean_independent, kTrajectories);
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
  // A profile with a different velocity and acceleration limit for every joint, so a value
  // hard-coded anywhere between the profile and the checker's limits fails the test.
  const std::vector<std::string>& simox = models::armar3SimoxJointNames();
  std::string json = R"({"robot": "armar3", "joints": {)";
  for (size_t i = 0; i < simox.size(); ++i)
    json += (i ? ", \"" : "\"") + simox[i] + "\": {\"velocity_limit\": " + std::to_string(1 + i) +
            ", \"acceleration_limit\": " + std::to_string(100 + i) + "}";
  json += "}}";
  const models::RobotProfile distinct = models::RobotProfile::parse(json, "distinct.json");
  // The builder takes them from the profile it is given ...
  models::Armar3Params params;
  params.allowed_collisions = false;
  params.profile = &distinct;
  const models::ModelDescription d = models::buildArmar3(params);
  for (size_t i = 0; i < simox.size(); ++i) {
    const int q = d.jointIndex(models::mjcfSafeName(simox[i]));
    ASSERT_GE(q, 0) << simox[i];
    EXPECT_EQ(d.joint(q).velocity_limit, static_cast<double>(1 + i)) << simox[i];
    EXPECT_EQ(d.joint(q).acceleration_limit, static_cast<double>(100 + i)) << simox[i];
  }
  // ... and so do the checker's limits.
  const auto robot = armar3Robot();
  const Trajectory bound = bindTrajectory(robot->model, Motion(robot->layout, 1));
  const Limits from_distinct = robotLimits(*robot, bound, &distinct);
  ASSERT_EQ(from_distinct.joint.size(), simox.size());
  for (size_t i = 0; i < simox.size(); ++i) {
    ASSERT_EQ(bound.joints[i].name, models::mjcfSafeName(simox[i]));
    EXPECT_EQ(from_distinct.joint[i].velocity, static_cast<double>(1 + i)) << simox[i];
    EXPECT_EQ(from_distinct.joint[i].acceleration, static_cast<double>(100 + i)) << simox[i];
  }
  // The shipped profile: Simox's 1 rad/s and 10 rad/s² for every joint, in the model as well.
  const Limits limits = robotLimits(*robot, bound);
  ASSERT_EQ(limits.joint.size(), 27u);
  for (size_t i = 0; i < limits.joint.size(); ++i) {
    EXPECT_DOUBLE_EQ(limits.joint[i].velocity, 1.0);
    EXPECT_DOUBLE_EQ(limits.joint[i].acceleration, 10.0);
    const models::JointDesc& j = robot->description->joint(robot->description->jointIndex(bound.joints[i].name));
    EXPECT_EQ(j.velocity_limit, *models::armar3DefaultProfile().limitsFor(j.name, simox[i]).velocity_limit);
    EXPECT_EQ(j.acceleration_limit, *models::armar3DefaultProfile().limitsFor(j.name, simox[i]).acceleration_limit);
  }
  const int elbow = robot->layout->componentIndex("Elbow_L");
  ASSERT_GE(elbow, 0);
  EXPECT_NEAR(limits.joint[elbow].lo, -122.96 * M_PI / 180, 1e-4);
  EXPECT_NEAR(limits.joint[elbow].hi, 55 * M_PI / 180, 1e-4);
}

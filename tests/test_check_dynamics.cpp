// The dynamics checks (`check --dynamics`): TORQUE_LIMIT from inverse dynamics and BALANCE (the
// contact wrench a motion needs against what the stance feet can push), on the Unitree G1 and on
// ARMAR-III; the inverse-dynamics pass itself (standing still: the feet carry the weight under the
// centre of mass), its NNLS and support-polygon helpers.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>

#include "cli_runner.hpp"
#include "g1_fixtures.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/dynamics_track.hpp"
#include "mmmsim/validate/ground_track.hpp"
#include "mmmsim/validate/nnls.hpp"
#include "mmmsim/validate/support_polygon.hpp"
#include "mmmsim/validate/trajectory_generator.hpp"

namespace mmmsim {
namespace {

using test::g1Column;
using test::g1Robot;
using validate::ReasonCode;
using validate::Violation;

validate::RobotCheck checkG1(const Motion& m, bool dynamics = true) {
  validate::RobotCheckSettings s;
  s.options.dynamics = dynamics;
  return validate::checkOnRobot(g1Robot(), m, s);
}

std::string describe(const validate::RobotCheck& c) {
  std::string s;
  for (const Violation& v : c.result.violations)
    s += std::string(validate::codeName(v.code)) + (*v.detail ? std::string("/") + v.detail : "") + " " + std::to_string(v.frame_first) +
         "-" + std::to_string(v.frame_last) + " value " + std::to_string(v.value) + (v.joint >= 0 ? " " + c.trajectory.joints[v.joint].name : "") + "; ";
  return s;
}

/// Standing still at `home` for `frames` frames at `rate_hz`.
Motion g1Standing(int frames, double rate_hz = 100) {
  Motion m(g1Robot()->layout, frames);
  const Eigen::VectorXd home = test::g1HomeRow();
  for (int k = 0; k < frames; ++k) {
    m.timestamps_ms[static_cast<size_t>(k)] = k * 1000.0 / rate_hz;
    m.frames.row(k) = home.transpose();
  }
  return m;
}

TEST(CheckDynamics, StandingStillTheFeetCarryTheWeightUnderTheCentreOfMass) {
  const validate::RobotCheck c = checkG1(g1Standing(20));
  EXPECT_TRUE(c.result.pass) << describe(c);
  ASSERT_TRUE(c.result.dynamics);
  const validate::DynamicsTrack& d = *c.result.dynamics;
  ASSERT_TRUE(d.legged);
  EXPECT_NEAR(d.mass_kg, 33.34, 0.01);
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(d.computed[k]);
    EXPECT_NEAR(d.F_floor_N(k, 2), d.mass_kg * 9.81, 1e-6);
    EXPECT_NEAR(d.F_floor_N.row(k).head<2>().norm(), 0, 1e-6);
    EXPECT_NEAR(d.p_floor_cop_m(k, 0), d.p_floor_com_m(k, 0), 1e-6);
    EXPECT_NEAR(d.p_floor_cop_m(k, 1), d.p_floor_com_m(k, 1), 1e-6);
    EXPECT_LT(d.residual_force_N[k], 1e-3);
    EXPECT_EQ(d.stance_feet[k], 3);
  }
  std::printf("home: CoM/CoP (%.1f, %.1f) mm, %.1f mm inside the support polygon (%zu corners), peak torque ratio %.3f (%s)\n",
              d.p_floor_cop_m(0, 0) * 1e3, d.p_floor_cop_m(0, 1) * 1e3, d.cop_inside_m[0] * 1e3, d.support_polygon_m[0].size(),
              d.peak_torque_ratio[0], c.trajectory.joints[d.peak_torque_joint[0]].name.c_str());
}

struct Case {
  unsigned seed;
  double rate_hz;
};
const Case kCases[] = {{1, 100}, {2, 100}, {3, 50}, {4, 50}, {5, 100}, {6, 50}};

TEST(CheckDynamics, CleanStandingMotionsPassWithDynamics) {
  for (const Case& c : kCases) {
    const validate::RobotCheck r = checkG1(test::g1CleanMotion(c.seed, c.rate_hz));
    EXPECT_TRUE(r.result.pass) << "seed " << c.seed << ": " << describe(r);
    const validate::DynamicsTrack& d = *r.result.dynamics;
    double peak = 0, inside = INFINITY;
    for (int k = 0; k < r.trajectory.frameCount(); ++k) peak = std::max(peak, d.peak_torque_ratio[k]), inside = std::min(inside, d.cop_inside_m[k]);
    std::printf("seed %u %g Hz: peak torque ratio %.3f, CoP at least %.1f mm inside\n", c.seed, c.rate_hz, peak, inside * 1e3);
  }
}

/// `row` with the pelvis moved by `delta_world_m` and both feet kept where they were (leg IK).
Eigen::VectorXd pelvisMoved(const Eigen::VectorXd& row, const Eigen::Vector3d& delta_world_m) {
  Eigen::VectorXd out = row;
  out[g1Column("base_x")] += delta_world_m.x() * 1e3;
  out[g1Column("base_y")] += delta_world_m.y() * 1e3;
  out[g1Column("base_z")] += delta_world_m.z() * 1e3;
  for (const char* side : {"left", "right"}) out = test::g1MoveFoot(out, side, -delta_world_m);
  return out;
}

/// A smooth step 0 → 1 over [0, 1] (cosine), 0 before, 1 after.
double smoothStep(double s) { return s <= 0 ? 0 : s >= 1 ? 1 : 0.5 - 0.5 * std::cos(M_PI * s); }

/// Frames covered by the violations with `code`.
std::set<int> framesOf(const validate::RobotCheck& r, ReasonCode code) {
  std::set<int> frames;
  for (const Violation& v : r.result.violations)
    if (v.code == code)
      for (int k = v.frame_first; k <= v.frame_last; ++k) frames.insert(k);
  return frames;
}

TEST(CheckDynamics, FastWristTwistIsTorqueLimitAtItsFrames) {
  // A wrist-yaw flick of 0.4 rad out and back in 60 ms: ~2200 rad/s² on the wrist's rotor and hand
  // (armature 0.00425 kg·m²) needs ~10 N·m against the actuator's 5; the yaw axis keeps the hand's
  // centre of mass nearly still, so the feet feel nothing (no BALANCE).
  for (const Case& c : kCases) {
    Motion m = test::g1CleanMotion(c.seed, c.rate_hz);
    std::mt19937 rng(c.seed + 300);
    const int n = c.rate_hz > 60 ? 6 : 3;  // 60 ms
    const int first = 20 + static_cast<int>(rng() % (m.frameCount() - n - 40));
    const int col = g1Column("left_wrist_yaw_joint");  // (the right hand's twist touches the hip in some seeds)
    for (int k = first; k < first + n; ++k) m.frames(k, col) += 0.2 * (1 - std::cos(2 * M_PI * (k - first + 0.5) / n));
    const validate::RobotCheck r = checkG1(m);
    EXPECT_FALSE(r.result.pass);
    ASSERT_FALSE(r.result.violations.empty()) << "seed " << c.seed;
    double worst = 0;
    for (const Violation& v : r.result.violations) {
      EXPECT_EQ(v.code, ReasonCode::TorqueLimit) << "seed " << c.seed << ": " << describe(r);
      EXPECT_EQ(v.joint, col) << describe(r);
      EXPECT_GE(v.frame_first, first - 1) << describe(r);  // the three-frame stencil reaches one frame out
      EXPECT_LE(v.frame_last, first + n) << describe(r);
      EXPECT_EQ(v.limit, 5.0);
      worst = std::max(worst, v.value);
    }
    EXPECT_GT(worst, 8.0) << describe(r);
    // Without --dynamics the same motion passes: nothing else is wrong with it.
    EXPECT_TRUE(checkG1(m, false).result.pass);
  }
}

TEST(CheckDynamics, LeaningBeyondTheToesOrHeelsIsBalanceAtThoseFrames) {
  // The pelvis moves forward 150 mm (or back 140 mm) over 1 s with the feet kept flat, holds for
  // 0.5 s and comes back: the centre of mass ends up beyond the front (rear) edge of the feet's
  // contact points; BALANCE on the frames around the hold, nothing before or after the lean.
  for (const Case& c : kCases) {
    const bool forward = c.seed % 2;
    const int frames = static_cast<int>(3 * c.rate_hz), start = static_cast<int>(0.5 * c.rate_hz), ramp = static_cast<int>(c.rate_hz);
    const int hold = start + ramp, back = hold + static_cast<int>(0.5 * c.rate_hz);
    Motion m = g1Standing(frames, c.rate_hz);
    const Eigen::VectorXd home = test::g1HomeRow();
    const Eigen::Vector3d lean = forward ? Eigen::Vector3d(0.15, 0, -0.04) : Eigen::Vector3d(-0.14, 0, -0.04);
    for (int k = 0; k < frames; ++k) {
      const double s = smoothStep((k - start) / double(ramp)) - smoothStep((k - back) / double(ramp));
      m.frames.row(k) = pelvisMoved(home, s * lean).transpose();
    }
    const validate::RobotCheck r = checkG1(m);
    EXPECT_FALSE(r.result.pass);
    const std::set<int> balance = framesOf(r, ReasonCode::Balance);
    for (const Violation& v : r.result.violations) {
      EXPECT_EQ(v.code, ReasonCode::Balance) << "seed " << c.seed << ": " << describe(r);
      EXPECT_STREQ(v.detail, "cop");
      EXPECT_EQ(v.limit, -10.0);
    }
    for (int k = hold; k <= back; ++k) EXPECT_TRUE(balance.count(k)) << "seed " << c.seed << " frame " << k << ": " << describe(r);
    ASSERT_FALSE(balance.empty());
    EXPECT_GT(*balance.begin(), start) << describe(r);
    EXPECT_LT(*balance.rbegin(), back + ramp) << describe(r);
    // Held still, the centre of pressure is the centre of mass: beyond the support polygon by the
    // CoM's distance from its edge.
    const validate::DynamicsTrack& d = *r.result.dynamics;
    const int k = (hold + back) / 2;
    EXPECT_NEAR(d.p_floor_cop_m(k, 0), d.p_floor_com_m(k, 0), 1e-3);
    EXPECT_LT(d.cop_inside_m[k], -0.02) << "seed " << c.seed;
  }
}

TEST(CheckDynamics, FastPelvisSwayIsBalance) {
  // The pelvis 20 mm forward and back in 0.4 s (feet kept): 2.5 m/s² moves the centre of pressure
  // ~0.17 m (h/g · a), off the feet; at 4× slower the same sway passes.
  for (const Case& c : kCases) {
    for (double duration_s : {0.4, 1.6}) {
      const int frames = static_cast<int>(3 * c.rate_hz), first = static_cast<int>(0.8 * c.rate_hz);
      Motion m = g1Standing(frames, c.rate_hz);
      const Eigen::VectorXd home = test::g1HomeRow();
      const double angle = (c.seed % 3) * M_PI / 2;  // forward, sideways, back
      const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0);
      for (int k = 0; k < frames; ++k) {
        const double t_s = (k - first) / c.rate_hz;
        const double x = t_s > 0 && t_s < duration_s ? 0.01 * (1 - std::cos(2 * M_PI * t_s / duration_s)) : 0.0;
        m.frames.row(k) = pelvisMoved(home, x * dir).transpose();
      }
      const validate::RobotCheck r = checkG1(m);
      if (duration_s > 1) {
        EXPECT_TRUE(r.result.pass) << "seed " << c.seed << ": " << describe(r);
        continue;
      }
      EXPECT_FALSE(r.result.pass);
      ASSERT_FALSE(r.result.violations.empty()) << "seed " << c.seed;
      for (const Violation& v : r.result.violations) {
        EXPECT_EQ(v.code, ReasonCode::Balance) << "seed " << c.seed << ": " << describe(r);
        EXPECT_GE(v.frame_first, first - 1);
        EXPECT_LE(v.frame_last, first + static_cast<int>(duration_s * c.rate_hz) + 1);
      }
    }
  }
}

TEST(CheckDynamics, FreeFallPassesHoveringIsBalanceNoSupport) {
  // 0.3 s in the air, 0.5 m up (FLOATING needs 0.5 s): falling freely needs no wrench (the
  // quadratic stencil gets −g exactly), hovering needs the whole weight from nowhere.
  for (const Case& c : kCases) {
    for (bool hover : {false, true}) {
      const int frames = static_cast<int>(0.3 * c.rate_hz);
      Motion m = g1Standing(frames, c.rate_hz);
      for (int k = 0; k < frames; ++k) {
        const double t_s = k / c.rate_hz;
        m.frames(k, g1Column("base_z")) += 500.0 - (hover ? 0 : 0.5 * 9.81 * t_s * t_s * 1e3);
      }
      const validate::RobotCheck r = checkG1(m);
      if (!hover) {
        EXPECT_TRUE(r.result.pass) << describe(r);
        continue;
      }
      ASSERT_EQ(r.result.violations.size(), 1u) << describe(r);
      const Violation& v = r.result.violations[0];
      EXPECT_EQ(v.code, ReasonCode::Balance);
      EXPECT_STREQ(v.detail, "no_support");
      EXPECT_EQ(v.frame_first, 0);
      EXPECT_EQ(v.frame_last, frames - 1);
      EXPECT_NEAR(v.value, 33.34 * 9.81, 0.5);
    }
  }
}

TEST(CheckDynamics, DroppingFasterThanGravityIsBalancePull) {
  // Feet on the floor, the pelvis falls with 2 g (legs folding, 98 mm in 0.1 s): the floor would
  // have to pull the feet down; BALANCE "pull" on the falling frames, nothing before.
  for (const Case& c : kCases) {
    const int still = static_cast<int>(0.1 * c.rate_hz), drop = static_cast<int>(0.1 * c.rate_hz);
    Motion m = g1Standing(still + drop + 1, c.rate_hz);
    const Eigen::VectorXd home = test::g1HomeRow();
    for (int k = still; k <= still + drop; ++k) {
      const double t_s = (k - still) / c.rate_hz;
      m.frames.row(k) = pelvisMoved(home, {0, 0, -0.5 * 2 * 9.81 * t_s * t_s}).transpose();
    }
    const validate::RobotCheck r = checkG1(m);
    std::set<int> pull;
    for (const Violation& v : r.result.violations)
      if (v.code == ReasonCode::Balance && std::string(v.detail) == "pull") {
        for (int k = v.frame_first; k <= v.frame_last; ++k) pull.insert(k);
        EXPECT_LT(v.value, -0.5 * 33.34 * 9.81) << describe(r);  // about −m·g
      }
    for (int k = still + 1; k <= still + drop; ++k) EXPECT_TRUE(pull.count(k)) << "seed " << c.seed << " frame " << k << ": " << describe(r);
    for (const Violation& v : r.result.violations) EXPECT_GE(v.frame_first, still) << describe(r);
  }
}

TEST(CheckDynamics, SlowSquatAndSlowArmMotionPass) {
  for (const Case& c : kCases) {
    const int frames = static_cast<int>(4 * c.rate_hz), ramp = static_cast<int>(1.8 * c.rate_hz);
    Motion m = test::g1CleanMotion(c.seed, c.rate_hz, 4.0);  // the arms keep swinging
    for (int k = 0; k < frames; ++k) {
      const double s = smoothStep((k - 0.2 * c.rate_hz) / ramp) - smoothStep((k - 2.2 * c.rate_hz) / ramp);
      m.frames.row(k) = pelvisMoved(m.frames.row(k).transpose(), {0, 0, -0.10 * s}).transpose();
    }
    const validate::RobotCheck r = checkG1(m);
    EXPECT_TRUE(r.result.pass) << "seed " << c.seed << ": " << describe(r);
    double peak = 0;
    for (int k = 0; k < frames; ++k) peak = std::max(peak, r.result.dynamics->peak_torque_ratio[k]);
    EXPECT_GT(peak, 0.15);  // the knees work: more than standing's 0.11
    EXPECT_LT(peak, 0.5);
  }
}

TEST(CheckDynamics, NnlsMeetsItsOptimalityConditions) {
  // Random over- and under-determined problems: x ≥ 0; the gradient of the objective is 0 where
  // x > 0 and ≥ 0 where x = 0 (KKT), so no feasible point does better.
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0, 1);
  for (int trial = 0; trial < 200; ++trial) {
    const int rows = 2 + trial % 7, cols = 1 + (trial * 7) % 12;
    Eigen::MatrixXd A(rows, cols);
    Eigen::VectorXd b(rows);
    for (int i = 0; i < rows; ++i) {
      b[i] = g(rng);
      for (int j = 0; j < cols; ++j) A(i, j) = g(rng);
    }
    const double ridge = trial % 2 ? 1e-6 : (cols <= rows ? 0.0 : 1e-6);
    const validate::NnlsResult r = validate::nonNegativeLeastSquares(A, b, ridge);
    ASSERT_TRUE(r.converged) << trial;
    ASSERT_TRUE((r.x.array() >= 0).all()) << trial;
    const Eigen::VectorXd grad = A.transpose() * (A * r.x - b) + ridge * r.x;
    for (int j = 0; j < cols; ++j) {
      if (r.x[j] > 0) EXPECT_NEAR(grad[j], 0, 1e-8) << trial << " " << j;
      else EXPECT_GT(grad[j], -1e-8) << trial << " " << j;
    }
  }
  // A feasible non-negative solution is found exactly, and the ridge spreads it evenly.
  Eigen::MatrixXd A(1, 4);
  A << 1, 1, 1, 1;
  const validate::NnlsResult even = validate::nonNegativeLeastSquares(A, Eigen::VectorXd::Constant(1, 8.0), 1e-9);
  for (int j = 0; j < 4; ++j) EXPECT_NEAR(even.x[j], 2.0, 1e-6);
}

TEST(CheckDynamics, SupportPolygonHullAndSignedDistance) {
  using Eigen::Vector2d;
  const std::vector<Vector2d> p = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}, {1, 0}, {0.5, 1.5}};
  const std::vector<int> hull = convexHull(p);
  ASSERT_EQ(hull.size(), 4u);  // the square's corners; the midpoint (1, 0) and inner points dropped
  std::vector<Vector2d> ccw;
  for (int i : hull) ccw.push_back(p[static_cast<size_t>(i)]);
  double area2 = 0;
  for (size_t i = 0; i < ccw.size(); ++i) area2 += ccw[i].x() * ccw[(i + 1) % 4].y() - ccw[(i + 1) % 4].x() * ccw[i].y();
  EXPECT_NEAR(area2, 8.0, 1e-12);  // counter-clockwise: positive area
  EXPECT_NEAR(signedDistanceInside(ccw, {1, 1}), 1.0, 1e-12);
  EXPECT_NEAR(signedDistanceInside(ccw, {1.5, 1}), 0.5, 1e-12);
  EXPECT_NEAR(signedDistanceInside(ccw, {3, 1}), -1.0, 1e-12);
  EXPECT_NEAR(signedDistanceInside(ccw, {3, 3}), -std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(signedDistanceInside({{0, 0}, {2, 0}}, {1, 0}), 0.0, 1e-12);  // a segment has no inside
  EXPECT_NEAR(signedDistanceInside({{0, 0}}, {3, 4}), -5.0, 1e-12);
}

TEST(CheckDynamics, FootprintIsTheSoleCapsulesEndPoints) {
  // At home the feet are flat: 2 end points per sole capsule (3 per foot) within 1 mm of the floor.
  const validate::Robot& r = *g1Robot();
  sim::Data data(r.model);
  const Eigen::VectorXd home = test::g1HomeRow();
  for (int i = 0; i < r.layout->dof(); ++i)
    data->qpos[r.model->jnt_qposadr[r.model.jointId(r.layout->componentName(i))]] = i < 3 ? home[i] / 1000 : home[i];
  data.kinematics();
  for (const validate::GroundFoot& foot : r.ground->feet) {
    std::vector<Eigen::Vector3d> points;
    for (int g : foot.geoms) validate::footprintCandidates_world_m(*r.model.get(), *data.get(), g, r.ground->floor_geom, points);
    ASSERT_EQ(points.size(), 6u);
    for (const Eigen::Vector3d& p : points) EXPECT_NEAR(p.z(), 0.0, 1e-3);
    double lowest = INFINITY;
    for (int g : foot.geoms) lowest = std::min(lowest, validate::lowestPointAboveFloor_m(*r.model.get(), *data.get(), g, r.ground->floor_geom));
    double lowest_point = INFINITY;
    for (const Eigen::Vector3d& p : points) lowest_point = std::min(lowest_point, p.z());
    EXPECT_NEAR(lowest_point, lowest, 1e-12);  // the ground track's height is one of them
  }
}

TEST(CheckDynamics, ThresholdsComeFromTheDefinitionOrTheOptions) {
  EXPECT_EQ(g1Robot()->ground->dynamics.cop_margin_mm, 10.0);  // g1.json's dynamics block
  EXPECT_EQ(g1Robot()->ground->dynamics.flight_force_fraction, 0.05);
  // Standing at home the CoP is 78.7 mm inside: a 100 mm margin (the options' override) fails it.
  validate::RobotCheckSettings s;
  s.options.dynamics = true;
  s.options.dynamics_thresholds = models::DynamicsThresholds{100.0, 0.05};
  const validate::RobotCheck r = validate::checkOnRobot(g1Robot(), g1Standing(10), s);
  ASSERT_EQ(r.result.violations.size(), 1u) << describe(r);
  EXPECT_STREQ(r.result.violations[0].detail, "cop");
  EXPECT_EQ(r.result.violations[0].frame_last, 9);
  EXPECT_NEAR(r.result.violations[0].value, -78.7, 0.1);
  EXPECT_EQ(r.result.violations[0].limit, -100.0);
  // A definition's block: parsed, checked like ground_checks.
  const std::string head = R"({"robot": "x", "mjcf": {"source": "user"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}, )";
  const models::RobotDefinition d = models::RobotDefinition::parse(head + R"("dynamics": {"cop_margin_mm": 15, "comment": "c"}})", "d.json");
  EXPECT_EQ(d.dynamics.cop_margin_mm, 15.0);
  EXPECT_EQ(d.dynamics.flight_force_fraction, 0.05);
  EXPECT_THROW(models::RobotDefinition::parse(head + R"("dynamics": {"cop_margin": 15}})", "d.json"), InputError);
  EXPECT_THROW(models::RobotDefinition::parse(head + R"("dynamics": {"cop_margin_mm": -1}})", "d.json"), InputError);
}

// ARMAR-III: fixed base, no feet; torques where the profile has limits (none by default).

validate::RobotCheck checkArmar(const Motion& m, bool dynamics, std::optional<models::RobotProfile> profile = std::nullopt) {
  validate::RobotCheckSettings s;
  s.options.dynamics = dynamics;
  s.profile = std::move(profile);
  return validate::checkOnRobot(validate::armar3Robot(), m, s);
}

std::string number(double x) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", x);
  return text;
}

Motion armarClean(unsigned seed) {
  const auto robot = validate::armar3Robot();
  const validate::Trajectory bound = validate::bindTrajectory(robot->model, Motion(robot->layout, 1));
  std::mt19937_64 rng(seed);
  validate::TrajectoryGenerator generator(*robot, validate::robotLimits(*robot, bound));
  return generator.clean(rng);
}

TEST(CheckDynamics, ArmarCleanTrajectoriesStillPassAndOtherFindingsAreUnchanged) {
  for (unsigned seed : {1u, 2u, 3u}) {
    Motion m = armarClean(seed);
    const validate::RobotCheck off = checkArmar(m, false), on = checkArmar(m, true);
    EXPECT_FALSE(off.result.dynamics);  // nothing of the dynamics pass runs without --dynamics
    EXPECT_TRUE(off.result.pass);
    EXPECT_TRUE(on.result.pass);  // the shipped profile has no torque limits
    ASSERT_TRUE(on.result.dynamics);
    EXPECT_FALSE(on.result.dynamics->legged);
    for (int k = 0; k < m.frameCount(); ++k) ASSERT_TRUE(on.result.dynamics->computed[static_cast<size_t>(k)]);
    EXPECT_TRUE(on.result.dynamics->tau.allFinite());
    // A motion with findings: the same findings with and without --dynamics.
    m.frames(m.frameCount() / 2, 5) += 1.0;
    const validate::RobotCheck off2 = checkArmar(m, false), on2 = checkArmar(m, true);
    ASSERT_FALSE(off2.result.violations.empty());
    ASSERT_EQ(off2.result.violations.size(), on2.result.violations.size());
    for (size_t i = 0; i < off2.result.violations.size(); ++i) {
      EXPECT_EQ(off2.result.violations[i].code, on2.result.violations[i].code);
      EXPECT_EQ(off2.result.violations[i].frame_first, on2.result.violations[i].frame_first);
      EXPECT_EQ(off2.result.violations[i].value, on2.result.violations[i].value);
    }
  }
}

TEST(CheckDynamics, ArmarHeldStillNeedsTheGravityTorquesAndAProfileLimitIsTorqueLimit) {
  const auto robot = validate::armar3Robot();
  Motion still = armarClean(4);
  for (int k = 1; k < still.frameCount(); ++k) still.frames.row(k) = still.frames.row(0);
  const validate::RobotCheck c = checkArmar(still, true);
  EXPECT_TRUE(c.result.pass);
  const validate::DynamicsTrack& d = *c.result.dynamics;
  // Independently: qfrc_bias of mj_forward at rest is gravity (and no passive forces in ARMAR-III).
  sim::Data data(robot->model);
  for (int j = 0; j < c.trajectory.jointCount(); ++j) data->qpos[c.trajectory.joints[j].qpos_adr] = c.trajectory.q(5, j);
  mj_forward(robot->model.get(), data.get());
  double largest = 0;
  for (int j = 0; j < c.trajectory.jointCount(); ++j) {
    const int dof = robot->model->jnt_dofadr[c.trajectory.joints[j].joint_id];
    EXPECT_NEAR(d.tau(5, j), data->qfrc_bias[dof] - data->qfrc_passive[dof], 1e-9) << c.trajectory.joints[j].name;
    largest = std::max(largest, std::abs(d.tau(5, j)));
  }
  EXPECT_GT(largest, 1.0);  // something holds weight
  // A profile with a torque limit at 60 % of a joint's peak in a moving trajectory: TORQUE_LIMIT on
  // that joint, exactly at the frames where the pass's |τ| exceeds it.
  const Motion m = armarClean(5);
  const validate::RobotCheck moving = checkArmar(m, true);
  const validate::DynamicsTrack& dm = *moving.result.dynamics;
  int joint = -1;
  double peak = 0;
  for (int j = 0; j < c.trajectory.jointCount(); ++j) {
    if (c.trajectory.joints[j].translation) continue;
    const double p = dm.tau.col(j).cwiseAbs().maxCoeff();
    if (p > peak) peak = p, joint = j;
  }
  ASSERT_GE(joint, 0);
  const double limit = 0.6 * peak;
  const std::string name = robot->alias.count(c.trajectory.joints[joint].name) ? robot->alias.at(c.trajectory.joints[joint].name)
                                                                               : c.trajectory.joints[joint].name;
  const models::RobotProfile profile = models::RobotProfile::parse(
      R"({"robot": "armar3", "joints": {")" + name + R"(": {"torque_limit": )" + number(limit) + "}}}", "test.json");
  const validate::RobotCheck limited = checkArmar(m, true, profile);
  std::set<int> expected;
  for (int k = 0; k < m.frameCount(); ++k)
    if (std::abs(dm.tau(k, joint)) > limit) expected.insert(k);
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(framesOf(limited, ReasonCode::TorqueLimit), expected);
  for (const Violation& v : limited.result.violations) {
    EXPECT_EQ(v.code, ReasonCode::TorqueLimit);
    EXPECT_EQ(v.joint, joint);
    EXPECT_NEAR(v.limit, limit, 1e-12);
  }
}

// The command line: `mmmsim check --dynamics`, its JSON, text and HTML reports.

Motion g1Lean(double rate_hz = 100) {
  const int frames = static_cast<int>(3 * rate_hz);
  Motion m = g1Standing(frames, rate_hz);
  const Eigen::VectorXd home = test::g1HomeRow();
  for (int k = 0; k < frames; ++k) {
    const double s = smoothStep((k - 0.5 * rate_hz) / rate_hz) - smoothStep((k - 2 * rate_hz) / rate_hz);
    m.frames.row(k) = pelvisMoved(home, {0.15 * s, 0, -0.04 * s}).transpose();
  }
  return m;
}

TEST(CliCheckDynamics, G1LeanFailsBalanceOnlyWithDynamicsAndTheReportsShowIt) {
  test::TempDir dir;
  writeMotionText(dir / "lean.txt", g1Lean());
  const std::string g1 = "check --robot g1 --robot-mjcf " + test::g1SceneXml() + " " + dir / "lean.txt";
  auto r = test::runCli(g1 + " --report " + dir / "plain.json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("dynamics"), std::string::npos) << r.out;
  const nlohmann::json plain = nlohmann::json::parse(std::ifstream(dir / "plain.json"));
  EXPECT_FALSE(plain.contains("dynamics"));
  EXPECT_EQ(plain["summary"]["BALANCE"], 0);

  r = test::runCli(g1 + " --dynamics --report " + dir / "dyn.json --html " + dir / "dyn.html --no-picture");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("BALANCE"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("dynamics: peak torque"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "dyn.json"));
  EXPECT_EQ(j["summary"]["BALANCE"], 1);
  EXPECT_EQ(j["summary"]["TORQUE_LIMIT"], 0);
  ASSERT_EQ(j["violations"].size(), 1u) << j["violations"].dump();
  EXPECT_EQ(j["violations"][0]["code"], "BALANCE");
  EXPECT_EQ(j["violations"][0]["detail"], "cop");
  EXPECT_EQ(j["violations"][0]["unit"], "mm");
  EXPECT_GT(j["violations"][0]["value"].get<double>(), 20.0);
  const nlohmann::json& d = j["dynamics"];
  EXPECT_EQ(d["frames_computed"], 300);
  EXPECT_EQ(d["peak_torque_ratio_per_frame"].size(), 300u);
  EXPECT_EQ(d["cop_margin_mm_per_frame"].size(), 300u);
  EXPECT_NEAR(d["mass_kg"].get<double>(), 33.34, 0.01);
  EXPECT_EQ(d["thresholds"]["cop_margin_mm"], 10.0);
  EXPECT_LT(d["min_cop_margin_mm"].get<double>(), -20.0);
  EXPECT_LT(d["peak_torque_ratio"].get<double>(), 1.0);
  EXPECT_EQ(d["peak_torque_ratio_per_joint"].size(), 29u);  // the 29 actuated hinges
  std::ifstream html_in(dir / "dyn.html");
  const std::string html((std::istreambuf_iterator<char>(html_in)), std::istreambuf_iterator<char>());
  EXPECT_NE(html.find("worst BALANCE (cop), frame"), std::string::npos);
  EXPECT_NE(html.find("<polygon"), std::string::npos);
  EXPECT_NE(html.find("centre of pressure ("), std::string::npos);
}

TEST(CliCheckDynamics, ArmarPassesWithDynamicsAndSaysItHasNoTorqueLimits) {
  test::TempDir dir;
  writeMotionText(dir / "armar.txt", armarClean(7));
  auto r = test::runCli("check --robot armar3 --dynamics " + dir / "armar.txt" + " --report " + dir / "a.json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("dynamics: no joint has a torque limit"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "a.json"));
  EXPECT_TRUE(j["dynamics"]["peak_torque_ratio"].is_null());
  EXPECT_FALSE(j["dynamics"].contains("cop_margin_mm_per_frame"));
}

}  // namespace
}  // namespace mmmsim

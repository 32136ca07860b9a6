// Generic retargeting MMM → G1 (converters/robot_retarget): the MMM zero pose maps to G1's zero
// pose; joint limits hold; the per-segment orientation error between the MMM and G1 (after the
// zero-pose alignment) stays within the bounds measured on kitml_00001 and bundled scenarios;
// stance feet stay put; the result is deterministic.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>

#include "g1_fixtures.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/sim/qpos_map.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim {
namespace {

using converters::RobotRetarget;

std::string kitml() { return std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml"; }

RobotRetarget& g1Retarget(double height_m) {
  static std::map<double, std::unique_ptr<RobotRetarget>> cache;
  auto& r = cache[height_m];
  if (!r) {
    const auto robot = test::g1Robot();
    r = std::make_unique<RobotRetarget>(robot->model, robot->layout, *robot->definition, height_m);
  }
  return *r;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::min<double>(v.size() - 1, std::floor(q * (v.size() - 1) + 0.5)))];
}

/// The segment groups of the report: errors pooled over left and right.
std::string groupOf(const std::string& segment) {
  const auto u = segment.find("_left") != std::string::npos ? segment.find("_left") : segment.find("_right");
  return u == std::string::npos ? segment : segment.substr(0, u);
}

std::map<std::string, std::vector<double>> groupErrors(const RobotRetarget& rt, const Motion& mmm, const Motion& robot) {
  const auto err = rt.segmentErrorsDeg(mmm, robot);
  std::map<std::string, std::vector<double>> groups;
  for (size_t s = 0; s < err.size(); ++s) {
    auto& g = groups[groupOf(rt.segments()[s].name)];
    g.insert(g.end(), err[s].begin(), err[s].end());
  }
  return groups;
}

void expectWithinLimits(const Motion& robot) {
  const mjModel* m = test::g1Robot()->model.get();
  for (int i = 0; i < robot.dof(); ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, robot.layout->componentName(i).c_str());
    if (!m->jnt_limited[j]) continue;
    EXPECT_GE(robot.frames.col(i).minCoeff(), m->jnt_range[2 * j]) << robot.layout->componentName(i);
    EXPECT_LE(robot.frames.col(i).maxCoeff(), m->jnt_range[2 * j + 1]) << robot.layout->componentName(i);
  }
}

Motion mmmStanding(int frames, double height_m) {
  Motion m(mmmLayout(), frames);
  for (int k = 0; k < frames; ++k) m.timestamps_ms[static_cast<size_t>(k)] = 10.0 * k;
  m.frames.col(mmmLayout()->componentIndex("RTtz_joint")).setConstant(0.530 * height_m * 1000.0);
  return m;
}

TEST(RobotRetarget, ZeroPoseMapsToTheRobotsZeroPose) {
  // A definition without retarget_reference: the MMM zero pose is the robot's zero pose.
  const auto robot = test::g1Robot();
  models::RobotDefinition def = *robot->definition;
  def.retarget_reference.clear();
  RobotRetarget rt(robot->model, robot->layout, def, 1.75);
  const Eigen::VectorXd zero = rt.zeroPoseRow();
  for (int i = 0; i < zero.size(); ++i) {
    if (i != test::g1Column("base_z")) {
      EXPECT_EQ(zero[i], 0.0) << i;
    }
  }
  EXPECT_NEAR(zero[test::g1Column("base_z")], 793.0, 10.0);  // soles on the floor
  const Motion standing = mmmStanding(20, 1.75);
  const Motion out = rt.retarget(standing);
  for (int k = 0; k < out.frameCount(); ++k) EXPECT_LT((out.frames.row(k).transpose() - zero).cwiseAbs().maxCoeff(), 1e-6) << k;
  for (const auto& e : rt.segmentErrorsDeg(standing, out)) EXPECT_LT(*std::max_element(e.begin(), e.end()), 1e-6);
}

TEST(RobotRetarget, ZeroPoseMapsToTheDefinitionsReferencePose) {
  // G1's definition: the hanging human forearm is G1's elbow at +π/2 (its zero points forward).
  RobotRetarget& rt = g1Retarget(1.75);
  const Eigen::VectorXd ref = rt.zeroPoseRow();
  EXPECT_DOUBLE_EQ(ref[test::g1Column("left_elbow_joint")], M_PI / 2);
  EXPECT_DOUBLE_EQ(ref[test::g1Column("right_elbow_joint")], M_PI / 2);
  const Motion out = rt.retarget(mmmStanding(20, 1.75));
  for (int k = 0; k < out.frameCount(); ++k) EXPECT_LT((out.frames.row(k).transpose() - ref).cwiseAbs().maxCoeff(), 1e-6) << k;
}

TEST(RobotRetarget, UnknownReferenceJointNamesTheDefinition) {
  const auto robot = test::g1Robot();
  models::RobotDefinition def = *robot->definition;
  def.retarget_reference["no_such_joint"] = 0.1;
  try {
    RobotRetarget rt(robot->model, robot->layout, def, 1.75);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_joint"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("g1"), std::string::npos) << e.what();
  }
}

struct Measured {
  std::string name;
  Motion mmm;
  double height_m;
  std::map<std::string, double> p95_bound_deg;  ///< per segment group
};

// p95 bounds per segment group, measured (Release, this commit) and rounded up by ~10 %. Since the
// foot plan (stance feet flat on their pins, swing feet on planned paths with 40 mm clearance)
// kitml_00001's foot / pelvis / shank / thigh p95 are 25.7 / 17.5 / 11.5 / 9.8° (were 21.8 / 14.0 /
// 8.6 / 9.0° with the feet following the human); the scenarios' arms 9.5 / 8.1° (were 8.3 / 6.6°)
// since the reference's shoulder roll is 0.25 rad (was 0.2). kitml_00001:
// its captured feet stand tilted by 6–8° (the unconstrained solve follows them, sinking the sole
// 20–33 mm into the floor); with the floor residuals the stance feet stay flat, so the foot error
// is the human's tilt (median 17°, the ankle roll's ±15° and the pinned soles pass some of it up
// the leg and to the pelvis). The waist's ±30° and the head fixed on the torso leave torso and head
// 6–12° off; the arms follow within 3°. The scenarios move the arms only (the legs stay exact).
// The self-distance term (hands kept off the hip and thigh capsules) and the foot plan (swing
// clearance, flat stance feet) together: bounds re-measured after both.
const std::map<std::string, double> kKitmlBoundsDeg{{"foot", 28.5}, {"forearm", 2.5}, {"hand", 2.4}, {"head", 18.0}, {"pelvis", 19.5},
                                                     {"shank", 12.7}, {"thigh", 13.5}, {"torso", 14.0}, {"upper_arm", 3.2}};
const std::map<std::string, double> kScenarioBoundsDeg{{"foot", 0.1}, {"forearm", 9.0}, {"hand", 2.1}, {"head", 13.0}, {"pelvis", 4.8},
                                                       {"shank", 0.6}, {"thigh", 0.6},  {"torso", 5.0},  {"upper_arm", 10.5}};
// clap brings the hands together through each other: the self-distance term stops them 2 mm
// apart, so its arms are off by what that costs.
const std::map<std::string, double> kClapBoundsDeg{{"foot", 0.1}, {"forearm", 10.2}, {"hand", 8.4}, {"head", 13.0}, {"pelvis", 4.8},
                                                   {"shank", 0.6}, {"thigh", 0.6},  {"torso", 5.0},  {"upper_arm", 18.0}};

Measured kitmlMotion() {
  const converters::MotionRead r = converters::readMotionAnyDetailed(kitml(), converters::MotionFormat::Kit);
  return {"kitml_00001", r.motion, r.height_m.value_or(1.75), kKitmlBoundsDeg};
}

Measured scenarioMmm(const std::string& name) {
  const auto path = std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/" + name + ".json";
  const scenarios::Scenario s = scenarios::loadScenario(path, mmmLayout());
  return {name, scenarios::scenarioMotion(s, mmmLayout()), 1.75, name == "clap" ? kClapBoundsDeg : kScenarioBoundsDeg};
}

TEST(RobotRetarget, SegmentErrorsWithinMeasuredBounds) {
  std::vector<Measured> motions{kitmlMotion()};
  for (const char* s : {"wave", "reach_forward", "bow", "clap"}) motions.push_back(scenarioMmm(s));
  for (const Measured& m : motions) {
    SCOPED_TRACE(m.name);
    RobotRetarget& rt = g1Retarget(m.height_m);
    converters::RobotRetargetReport rep;
    const Motion out = rt.retarget(m.mmm, &rep);
    ASSERT_EQ(out.frameCount(), m.mmm.frameCount());
    EXPECT_EQ(out.timestamps_ms, m.mmm.timestamps_ms);
    expectWithinLimits(out);
    std::printf("%s: %d frames, %.0f frames/s, %.1f iterations/frame, %d not converged, stance", m.name.c_str(), rep.frames,
                rep.frames / rep.seconds, double(rep.iterations) / rep.frames, rep.frames_not_converged);
    for (size_t f = 0; f < rep.feet.size(); ++f) std::printf(" %s %d", rep.feet[f].c_str(), rep.stance_frames[f]);
    std::printf("\n");
    for (const auto& [group, e] : groupErrors(rt, m.mmm, out)) {
      std::printf("  %-10s median %6.2f°  p95 %6.2f°  max %6.2f°\n", group.c_str(), quantile(e, 0.5), quantile(e, 0.95), quantile(e, 1.0));
      ASSERT_TRUE(m.p95_bound_deg.count(group)) << group;
      EXPECT_LE(quantile(e, 0.95), m.p95_bound_deg.at(group)) << group;
    }
  }
}

// The self-distance term: clap drives G1's hands into each other. Without the term the check
// finds the hand pair penetrating at the frames; with it every frame keeps the pair apart (the
// frames themselves; between frames is adapt's re-check round).
TEST(RobotRetarget, SelfDistanceTermKeepsTheHandsApart) {
  const Measured m = scenarioMmm("clap");
  const auto robot = test::g1Robot();
  validate::RobotCheckSettings frames_only;
  frames_only.options.check_between_frames = false;
  for (const bool term : {false, true}) {
    SCOPED_TRACE(term ? "with the term" : "without");
    converters::RobotRetargetOptions o;
    o.self_collision = term;
    const RobotRetarget rt(robot->model, robot->layout, *robot->definition, m.height_m, o);
    const validate::RobotCheck c = validate::checkOnRobot(robot, rt.retarget(m.mmm), frames_only);
    const int collisions = c.result.count(validate::ReasonCode::SelfCollision);
    if (!term) {
      ASSERT_GE(collisions, 1);
      double deepest_mm = 0;
      for (const validate::Violation& v : c.result.violations) deepest_mm = std::min(deepest_mm, v.value);
      EXPECT_LT(deepest_mm, -20.0) << "the hands go well into each other";
    } else {
      EXPECT_EQ(collisions, 0);
      EXPECT_TRUE(c.result.pass) << c.result.violations.size();
    }
  }
}

TEST(RobotRetarget, Deterministic) {
  const Measured m = kitmlMotion();
  const Motion a = g1Retarget(m.height_m).retarget(m.mmm);
  const auto robot = test::g1Robot();
  RobotRetarget fresh(robot->model, robot->layout, *robot->definition, m.height_m);
  const Motion b = fresh.retarget(m.mmm);
  EXPECT_EQ(a.frames, b.frames);  // bit for bit, also across instances
}

TEST(RobotRetarget, StanceFeetStayPinnedOnTheFloor) {
  const Measured m = kitmlMotion();
  RobotRetarget& rt = g1Retarget(m.height_m);
  converters::RobotRetargetReport rep;
  const Motion out = rt.retarget(m.mmm, &rep);
  const auto robot = test::g1Robot();
  const mjModel* mm = robot->model.get();
  sim::Data data(robot->model);
  sim::QposMap map(robot->layout, robot->model);
  Eigen::VectorXd qpos = Eigen::Map<const Eigen::VectorXd>(mm->qpos0, mm->nq);
  ASSERT_EQ(rep.feet.size(), 2u);
  for (size_t f = 0; f < rep.feet.size(); ++f) {
    SCOPED_TRACE(rep.feet[f]);
    EXPECT_GT(rep.stance_frames[f], out.frameCount() / 3);  // kitml_00001 is mostly standing
    const int site = mj_name2id(mm, mjOBJ_SITE, (rep.feet[f] + "_foot").c_str());
    Eigen::Vector3d pin;
    double worst_slip_mm = 0, worst_height_mm = 0;
    for (int k = 0; k < out.frameCount(); ++k) {
      if (!rep.stance[f][static_cast<size_t>(k)]) continue;
      map.toQpos(out.frames.row(k).transpose(), qpos);
      data.setQpos(qpos.data());
      const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(data->site_xpos + 3 * site);
      if (k == 0 || !rep.stance[f][static_cast<size_t>(k - 1)]) pin = p;
      worst_slip_mm = std::max(worst_slip_mm, 1e3 * (p - pin).head<2>().norm());
      worst_height_mm = std::max(worst_height_mm, 1e3 * std::abs(p.z() - pin.z()));
    }
    std::printf("%s: %d stance frames, slip ≤ %.2f mm, height change ≤ %.2f mm\n", rep.feet[f].c_str(), rep.stance_frames[f],
                worst_slip_mm, worst_height_mm);
    // Measured 0.7 / 1.6 mm slip and 4.3 / 11.2 mm height change (left / right; before the foot
    // plan 2.6 / 8.5 mm): the pin is soft (w_c) against the floor residuals (w_f = 100 w_c), so the
    // pinned site rises a few mm rather than a box corner sinking; FOOT_SKATING allows 20 mm of slip.
    EXPECT_LT(worst_slip_mm, 3.0);
    EXPECT_LT(worst_height_mm, 14.5);
  }
}

TEST(RobotRetarget, SettleContactsPutsALoweredPathBackOnTheFloor) {
  // adapt's low-pass moves feet into the floor and off their pins; settleContacts must undo that.
  // Here the whole retargeted walk is pushed 8 mm down and 10 mm sideways: every sole is in the
  // floor (GROUND_PENETRATION) and the stance feet have left their pins.
  const Measured m = kitmlMotion();
  RobotRetarget& rt = g1Retarget(m.height_m);
  converters::RobotRetargetReport rep;
  const Motion planned = rt.retarget(m.mmm, &rep);
  const auto robot = test::g1Robot();
  Motion pushed = planned;
  const int bx = robot->layout->componentIndex("base_x"), bz = robot->layout->componentIndex("base_z");
  pushed.frames.col(bz).array() -= 8.0;  // mm: beyond GROUND_PENETRATION's 5 mm
  pushed.frames.col(bx).array() += 10.0;
  const validate::RobotCheck before = validate::checkOnRobot(robot, pushed);
  ASSERT_GT(before.result.count(validate::ReasonCode::GroundPenetration), 0);
  converters::SettleReport settle;
  const Motion settled = rt.settleContacts(pushed, planned, rep.stance, &settle);
  const validate::RobotCheck after = validate::checkOnRobot(robot, settled);
  EXPECT_EQ(after.result.count(validate::ReasonCode::GroundPenetration), 0);
  EXPECT_EQ(after.result.count(validate::ReasonCode::FootSkating), 0);
  EXPECT_EQ(after.result.count(validate::ReasonCode::JointLimit), 0);
  EXPECT_GT(settle.stance_phases, 2);
  EXPECT_GT(settle.largest_foot_move_mm, 10.0);  // it did move the feet back …
  std::printf("settle: %d phases, feet moved ≤ %.1f mm, hinges ≤ %.3f rad, %d frames not converged\n", settle.stance_phases,
              settle.largest_foot_move_mm, settle.largest_hinge_change_rad, settle.frames_not_converged);
  EXPECT_LT(settle.largest_hinge_change_rad, 0.5);  // … with the legs, not by another pose
  // the upper body keeps its orientations: the arms' joints are those of the pushed path
  const int elbow = robot->layout->componentIndex("left_elbow_joint");
  ASSERT_GE(elbow, 0);
  EXPECT_LT((settled.frames.col(elbow) - pushed.frames.col(elbow)).cwiseAbs().maxCoeff(), 0.02);
  // and it is deterministic
  EXPECT_EQ(rt.settleContacts(pushed, planned, rep.stance).frames, settled.frames);
}

/// One row of the README's table: the check's findings, the feet and the balance of a retargeted motion.
struct Row {
  validate::CheckResult check;
  double slip_max_mm = 0, foot_low_mm = 1e9, foot_high_mm = -1e9;
  converters::RobotRetargetReport rep;
};

Row measureRow(const std::string& name, const Motion& mmm, double height_m, const converters::RobotRetargetOptions& o) {
  const auto robot = test::g1Robot();
  RobotRetarget rt(robot->model, robot->layout, *robot->definition, height_m, o);
  Row row;
  const Motion out = rt.retarget(mmm, &row.rep);
  const validate::RobotCheck rc = validate::checkOnRobot(robot, out);
  row.check = rc.result;
  const validate::GroundTrack track = validate::trackGround(*robot->model.get(), rc.trajectory, *robot->ground);
  // Slip: a pinned foot's site from where its stance began (the report's stance phases).
  for (size_t f = 0; f < row.rep.feet.size(); ++f) {
    Eigen::Vector2d start = Eigen::Vector2d::Zero();
    for (int k = 0; k < out.frameCount(); ++k) {
      row.foot_low_mm = std::min(row.foot_low_mm, 1e3 * track.foot_height_m(k, static_cast<Eigen::Index>(f)));
      row.foot_high_mm = std::max(row.foot_high_mm, 1e3 * track.foot_height_m(k, static_cast<Eigen::Index>(f)));
      if (!row.rep.stance[f][static_cast<size_t>(k)]) continue;
      const Eigen::Vector2d p = track.p_floor_site_m[f].row(k).head<2>().transpose();
      if (k == 0 || !row.rep.stance[f][static_cast<size_t>(k - 1)]) start = p;
      row.slip_max_mm = std::max(row.slip_max_mm, 1e3 * (p - start).norm());
    }
  }
  std::string findings;
  for (int c = 0; c < validate::kReasonCodeCount; ++c)
    if (row.check.count_per_code[static_cast<size_t>(c)])
      findings += fmt::format(" {} {}", validate::codeName(static_cast<validate::ReasonCode>(c)), row.check.count_per_code[static_cast<size_t>(c)]);
  const auto& b = row.rep.balance;
  std::printf("%s%s: %d frames, %.0f frames/s, %d passes | check:%s | slip ≤ %.1f mm, feet %.1f … %.1f mm | CoM margin min %.1f mm (%d of %d "
              "frames < %.0f mm), pelvis shift ≤ %.0f mm | flights %d (%d frames, %.0f mm), double supports lengthened %d\n",
              name.c_str(), b.applied ? " (balance)" : "", row.rep.frames, row.rep.frames / row.rep.seconds, row.rep.passes,
              findings.empty() ? " none" : findings.c_str(), row.slip_max_mm, row.foot_low_mm, row.foot_high_mm, b.com_margin_min_after_mm,
              b.com_outside_after, b.support_frames, o.balance.com_margin_mm, b.largest_pelvis_shift_mm, row.rep.flights,
              row.rep.flight_frames, row.rep.largest_flight_shift_mm, row.rep.lengthened_double_supports);
  return row;
}

TEST(RobotRetarget, KitmlPassesTheG1Check) {
  // The foot plan's purpose: no ground finding (before: FOOT_SKATING 5, 29–150 mm), and nothing else.
  const Measured m = kitmlMotion();
  const Row row = measureRow(m.name, m.mmm, m.height_m, {});
  EXPECT_EQ(row.check.count(validate::ReasonCode::FootSkating), 0);
  EXPECT_EQ(row.check.count(validate::ReasonCode::GroundPenetration), 0);
  EXPECT_EQ(row.check.count(validate::ReasonCode::Floating), 0);
  EXPECT_TRUE(row.check.pass);
  EXPECT_GT(row.foot_high_mm, 40.0);  // the swing clearance
  EXPECT_LT(row.slip_max_mm, 6.0);
}

TEST(RobotRetarget, DISABLED_MeasuredTable) {  // a table printer, not a test: run with --gtest_also_run_disabled_tests
  // The README's table (printed; asserts only that every motion was retargeted), 6 s: run with
  // MMMSIM_RETARGET_TABLE set — empty for kitml_00001 and the scenarios, or path[:path…] (KIT XML,
  // BVH, text) for more (cmu_131_01.bvh, a fitted cmu_01_01).
  if (!std::getenv("MMMSIM_RETARGET_TABLE")) GTEST_SKIP() << "MMMSIM_RETARGET_TABLE not set";
  std::vector<std::pair<std::string, std::pair<Motion, double>>> motions;
  const Measured k = kitmlMotion();
  motions.push_back({k.name, {k.mmm, k.height_m}});
  for (const char* s : {"wave", "reach_forward", "bow", "clap"}) {
    const Measured m = scenarioMmm(s);
    motions.push_back({m.name, {m.mmm, m.height_m}});
  }
  {
    const std::string list = std::getenv("MMMSIM_RETARGET_TABLE");
    for (size_t a = 0; a < list.size();) {
      const size_t b = std::min(list.find(':', a), list.size());
      const converters::MotionRead r = converters::readMotionAnyDetailed(list.substr(a, b - a), converters::MotionFormat::Auto);
      motions.push_back({list.substr(a, b - a), {r.motion, r.height_m.value_or(1.75)}});
      a = b + 1;
    }
  }
  {
    converters::RobotRetargetOptions o;
    o.swing.enabled = false;  // the first pass alone: the retargeting before the foot plan
    measureRow(k.name + " (first pass only)", k.mmm, k.height_m, o);
  }
  for (const auto& [name, mh] : motions) {
    for (bool balance : {false, true}) {
      converters::RobotRetargetOptions o;
      o.balance.enabled = balance;
      const Row row = measureRow(name, mh.first, mh.second, o);
      EXPECT_EQ(row.rep.frames, mh.first.frameCount());
      if (!balance) {
        const auto robot = test::g1Robot();
        RobotRetarget rt(robot->model, robot->layout, *robot->definition, mh.second, o);
        const Motion out = rt.retarget(mh.first);
        std::printf("  segment errors median / p95:");
        for (const auto& [group, e] : groupErrors(rt, mh.first, out)) std::printf(" %s %.1f / %.1f", group.c_str(), quantile(e, 0.5), quantile(e, 0.95));
        std::printf("\n");
      }
    }
  }
}

/// A standing MMM that jumps: from 1.0 s for 0.3 s its root rises (up to 200 mm) and moves 300 mm
/// forward (MMM +y), then it stands on at the landing place.
Motion mmmJump(double height_m) {
  Motion m = mmmStanding(250, height_m);
  const int ty = mmmLayout()->componentIndex("RTty_joint"), tz = mmmLayout()->componentIndex("RTtz_joint");
  for (int k = 100; k < 250; ++k) {
    const double tau = std::min(1.0, (k - 100) / 30.0);
    m.frames(k, ty) += 300.0 * tau;
    m.frames(k, tz) += 200.0 * std::sin(M_PI * tau);
  }
  return m;
}

TEST(RobotRetarget, FlightBecomesSupportOnTheTakeOffPins) {
  RobotRetarget& rt = g1Retarget(1.75);
  converters::RobotRetargetReport rep;
  const Motion out = rt.retarget(mmmJump(1.75), &rep);
  EXPECT_EQ(rep.flights, 1);
  EXPECT_GE(rep.flight_frames, 20);
  EXPECT_LE(rep.flight_frames, 40);
  // The removed displacement: the 300 mm jump × G1's leg ratio (0.84 … 0.86 robot / human pelvis height).
  EXPECT_NEAR(rep.largest_flight_shift_mm, 300.0 * rt.limbRatios()[0].second, 15.0);
  // The robot does not travel: its base ends where it started (measured 20 mm back: the removed
  // displacement is the feet's, scaled by their landmark ratio, the pelvis target's by the leg
  // ratio), and both feet stay pinned throughout.
  const int bx = test::g1Column("base_x"), by = test::g1Column("base_y");
  EXPECT_NEAR(out.frames(out.frameCount() - 1, bx), out.frames(0, bx), 30.0);
  EXPECT_NEAR(out.frames(out.frameCount() - 1, by), out.frames(0, by), 10.0);
  for (size_t f = 0; f < rep.feet.size(); ++f)
    EXPECT_EQ(rep.stance_frames[f], out.frameCount()) << rep.feet[f];
}

TEST(RobotRetarget, FlightKeptWhenAsked) {
  const auto robot = test::g1Robot();
  converters::RobotRetargetOptions o;
  o.swing.flight_to_support = false;
  RobotRetarget rt(robot->model, robot->layout, *robot->definition, 1.75, o);
  converters::RobotRetargetReport rep;
  const Motion out = rt.retarget(mmmJump(1.75), &rep);
  EXPECT_EQ(rep.flights, 0);
  // It travels with the human (the 300 mm forward is the robot's +x).
  EXPECT_GT(out.frames(out.frameCount() - 1, test::g1Column("base_x")) - out.frames(0, test::g1Column("base_x")), 200.0);
}

TEST(RobotRetarget, BalanceBringsTheCentreOfMassOverTheFeet) {
  // kitml_00001 (standing, then steps): without the correction the CoM's projection is closer than
  // 20 mm to the edge of the support polygon (or outside it) on 148 of 378 frames, 180 mm outside at
  // worst (single support: the human's CoM between its feet); with it 26 frames, 11.7 mm outside at
  // worst (measured). Not yet every frame: README.md.
  const Measured m = kitmlMotion();
  const auto robot = test::g1Robot();
  converters::RobotRetargetOptions o;
  o.balance.enabled = true;
  RobotRetarget rt(robot->model, robot->layout, *robot->definition, m.height_m, o);
  converters::RobotRetargetReport rep;
  rt.retarget(m.mmm, &rep);
  const auto& b = rep.balance;
  std::printf("balance: CoM closer than %.0f mm on %d → %d of %d frames, worst %.1f → %.1f mm; ZMP %d → %d, worst %.0f → %.0f mm; "
              "largest pelvis shift %.0f mm, %d iterations, %.0f frames/s\n",
              o.balance.com_margin_mm, b.com_outside_before, b.com_outside_after, b.support_frames, b.com_margin_min_before_mm,
              b.com_margin_min_after_mm, b.zmp_outside_before, b.zmp_outside_after, b.zmp_margin_min_before_mm, b.zmp_margin_min_after_mm,
              b.largest_pelvis_shift_mm, b.iterations, rep.frames / rep.seconds);
  EXPECT_TRUE(b.applied);
  EXPECT_EQ(b.support_frames, 378);
  EXPECT_GT(b.com_outside_before, 140);                   // the correction is needed …
  EXPECT_LT(b.com_margin_min_before_mm, -100.0);
  // … and brings the CoM over the feet: 16 frames (30 before swing feet were held sideways until
  // 24 mm up and pass 1 was solved without the self-distance term)
  EXPECT_LE(b.com_outside_after, 24);
  EXPECT_GT(b.com_margin_min_after_mm, -15.0);
  ASSERT_EQ(b.com_margin_mm.size(), 378u);
  // Off by default: the report still measures the output.
  converters::RobotRetargetReport off;
  g1Retarget(m.height_m).retarget(m.mmm, &off);
  EXPECT_FALSE(off.balance.applied);
  EXPECT_EQ(off.balance.com_outside_after, off.balance.com_outside_before);
  EXPECT_GT(off.balance.com_outside_after, 140);
}

}  // namespace
}  // namespace mmmsim

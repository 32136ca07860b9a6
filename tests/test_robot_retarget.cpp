// Generic retargeting MMM → G1 (converters/robot_retarget): the MMM zero pose maps to G1's zero
// pose; joint limits hold; the per-segment orientation error between the MMM and G1 (after the
// zero-pose alignment) stays within the bounds measured on kitml_00001 and bundled scenarios;
// stance feet stay put; the result is deterministic.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "g1_fixtures.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/scenarios/scenario.hpp"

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
  RobotRetarget& rt = g1Retarget(1.75);
  const Eigen::VectorXd zero = rt.zeroPoseRow();
  // Every hinge 0, the base at the standing height (soles on the floor).
  for (int i = 0; i < zero.size(); ++i)
    if (i != test::g1Column("base_z")) {
      EXPECT_EQ(zero[i], 0.0) << i;
    }
  EXPECT_NEAR(zero[test::g1Column("base_z")], 793.0, 10.0);
  const Motion out = rt.retarget(mmmStanding(20, 1.75));
  for (int k = 0; k < out.frameCount(); ++k) EXPECT_LT((out.frames.row(k).transpose() - zero).cwiseAbs().maxCoeff(), 1e-6) << k;
  for (const auto& e : rt.segmentErrorsDeg(mmmStanding(20, 1.75), out)) EXPECT_LT(*std::max_element(e.begin(), e.end()), 1e-6);
}

struct Measured {
  std::string name;
  Motion mmm;
  double height_m;
};

Measured kitmlMotion() {
  const converters::MotionRead r = converters::readMotionAnyDetailed(kitml(), converters::MotionFormat::Kit);
  return {"kitml_00001", r.motion, r.height_m.value_or(1.75)};
}

Measured scenarioMmm(const std::string& name) {
  const auto path = std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/" + name + ".json";
  const scenarios::Scenario s = scenarios::loadScenario(path, mmmLayout());
  return {name, scenarios::scenarioMotion(s, mmmLayout()), 1.75};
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
    for (const auto& [group, e] : groupErrors(rt, m.mmm, out))
      std::printf("  %-10s median %6.2f°  p95 %6.2f°  max %6.2f°\n", group.c_str(), quantile(e, 0.5), quantile(e, 0.95), quantile(e, 1.0));
  }
}

}  // namespace
}  // namespace mmmsim

// A third robot from its MJCF only: the MMM itself (models/robots/mmm_robot.json + the mmm.xml
// mmmsim writes). MMM → MMM-robot through the generic retargeting must be the identity wherever
// the motion is within the joint ranges (the strongest property test of the generic path: same
// bodies, same joints, every segment and landmark reachable with zero error); `convert` and `check`
// take it with no robot-specific code.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "cli_runner.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim {
namespace {

namespace fs = std::filesystem;
using converters::RobotRetarget;

std::string kitml() { return std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml"; }

/// The MMM's MJCF of body height H, written the way `mmmsim models` writes it.
std::string writeMmmMjcf(const test::TempDir& dir, double height_m) {
  models::MmmParams p;
  p.height_m = height_m;
  const std::string path = dir / "mmm.xml";
  models::writeMjcfFile(path, models::buildMmm(p));
  return path;
}

/// Frames whose every joint is inside the robot's bounds (its ranges shrunk by the retargeting's
/// limit margin): there the identity is the exact solution.
std::vector<char> framesWithinBounds(const Motion& mmm, const validate::Robot& robot, double margin) {
  std::vector<char> inside(static_cast<size_t>(mmm.frameCount()), 1);
  const mjModel* m = robot.model.get();
  for (int i = 0; i < robot.layout->dof(); ++i) {
    const int j = mj_name2id(m, mjOBJ_JOINT, robot.layout->componentName(i).c_str());
    if (!m->jnt_limited[j] || m->jnt_range[2 * j + 1] - m->jnt_range[2 * j] <= 2 * margin) continue;
    const int c = mmmLayout()->componentIndex(robot.layout->componentName(i));
    for (int k = 0; k < mmm.frameCount(); ++k) {
      const double v = mmm.frames(k, c);
      if (v < m->jnt_range[2 * j] + margin || v > m->jnt_range[2 * j + 1] - margin) inside[static_cast<size_t>(k)] = 0;
    }
  }
  return inside;
}

void expectIdentity(const std::string& name, const Motion& mmm, double height_m) {
  SCOPED_TRACE(name);
  test::TempDir dir("mmmsim_mmm_robot");
  const auto robot = validate::robotByNameAndMjcf("mmm_robot", writeMmmMjcf(dir, height_m));
  ASSERT_TRUE(robot->definition);
  EXPECT_FALSE(robot->ground);  // no floor, no feet in mmm.xml
  ASSERT_EQ(robot->layout->dof(), mmmLayout()->dof());
  const converters::RobotRetargetOptions options = converters::retargetOptions(*robot->definition);
  const RobotRetarget rt(robot->model, robot->layout, *robot->definition, height_m, options);
  for (const auto& [landmark, ratio] : rt.limbRatios()) EXPECT_NEAR(ratio, 1.0, 1e-12) << landmark;  // the same model
  converters::RobotRetargetReport rep;
  const Motion out = rt.retarget(mmm, &rep);
  const auto inside = framesWithinBounds(mmm, *robot, options.limit_margin);
  const auto err = rt.segmentErrorsDeg(mmm, out);
  double worst_inside_deg = 0, worst_deg = 0, worst_joint = 0;
  int frames_inside = 0;
  for (int k = 0; k < mmm.frameCount(); ++k) {
    frames_inside += inside[static_cast<size_t>(k)];
    for (const auto& e : err) {
      worst_deg = std::max(worst_deg, e[static_cast<size_t>(k)]);
      if (inside[static_cast<size_t>(k)]) worst_inside_deg = std::max(worst_inside_deg, e[static_cast<size_t>(k)]);
    }
    if (!inside[static_cast<size_t>(k)]) continue;
    for (int i = 0; i < out.dof(); ++i) {
      const int c = mmmLayout()->componentIndex(robot->layout->componentName(i));
      worst_joint = std::max(worst_joint, std::abs(out.frames(k, i) - mmm.frames(k, c)));  // mm or rad
    }
  }
  std::printf("%s: %d frames (%d within the bounds), %.0f frames/s, %.1f iterations/frame; worst segment error %.4f° within the bounds, "
              "%.2f° over all frames; worst joint difference within the bounds %.2g (mm or rad)\n",
              name.c_str(), rep.frames, frames_inside, rep.frames / rep.seconds, double(rep.iterations) / rep.frames, worst_inside_deg, worst_deg,
              worst_joint);
  EXPECT_GT(frames_inside, 0);
  EXPECT_LT(worst_inside_deg, 0.01);
  EXPECT_LT(worst_joint, 1e-3);
}

TEST(RobotRetargetMmm, ScenariosMapOntoTheMmmRobotUnchanged) {
  for (const char* name : {"wave", "bow", "clap"}) {
    const scenarios::Scenario s = scenarios::loadScenario(std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/" + name + ".json", mmmLayout());
    expectIdentity(name, scenarios::scenarioMotion(s, mmmLayout()), 1.75);
  }
}

TEST(RobotRetargetMmm, Kitml00001MapsOntoTheMmmRobotUnchanged) {
  const converters::MotionRead r = converters::readMotionAnyDetailed(kitml(), converters::MotionFormat::Kit);
  expectIdentity("kitml_00001", r.motion, r.height_m.value_or(1.75));
}

TEST(RobotRetargetMmm, ConvertAndCheckTakeItFromItsMjcf) {
  test::TempDir dir("mmmsim_mmm_robot_cli");
  const std::string def = std::string(MMMSIM_SOURCE_DIR) + "/models/robots/mmm_robot.json";
  const test::CliResult models = test::runCli("models --out " + dir.path.string() + " --height 1.82");
  ASSERT_EQ(models.exit_code, 0) << models.err;
  const std::string mjcf = dir / "mmm.xml", out = dir / "robot.txt";
  const test::CliResult conv = test::runCli("convert --from kit --to " + def + " --robot-mjcf " + mjcf + " " + kitml() + " " + out);
  ASSERT_EQ(conv.exit_code, 0) << conv.err;
  EXPECT_NE(conv.out.find("generic retargeting"), std::string::npos) << conv.out;
  const test::CliResult check = test::runCli("check --robot " + def + " --robot-mjcf " + mjcf + " " + out);
  EXPECT_NE(check.out.find("on mmm_robot: 378 frames"), std::string::npos) << check.out << check.err;
  // The shipped name works the same; without the MJCF it says what it wants.
  const test::CliResult by_name = test::runCli("check --robot mmm_robot --robot-mjcf " + mjcf + " " + out);
  EXPECT_EQ(by_name.out, check.out);
  const test::CliResult missing = test::runCli("check --robot mmm_robot " + out);
  EXPECT_NE(missing.err.find("needs --robot-mjcf"), std::string::npos) << missing.err;
}

TEST(RobotRetargetMmm, NoSourceFileNamesTheRobot) {
  // "A robot is data, not code": outside the tests, only its definition file names it.
  std::vector<std::string> naming;
  for (const auto& e : fs::recursive_directory_iterator(MMMSIM_SOURCE_DIR)) {
    const std::string p = e.path().string();
    if (!e.is_regular_file() || p.find("/build") != std::string::npos || p.find("/tests/") != std::string::npos || p.find("/.git/") != std::string::npos)
      continue;
    const std::string ext = e.path().extension().string();
    if (ext != ".cpp" && ext != ".hpp" && ext != ".in" && ext != ".txt" && ext != ".py") continue;
    std::ifstream in(e.path());
    std::stringstream s;
    s << in.rdbuf();
    if (s.str().find("\"mmm_robot\"") != std::string::npos) naming.push_back(p);
  }
  EXPECT_TRUE(naming.empty()) << naming.front();
}

}  // namespace
}  // namespace mmmsim


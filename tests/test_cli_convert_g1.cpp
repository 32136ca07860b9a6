// `mmmsim convert --from kit --to g1 --robot-mjcf scene.xml IN OUT`: generic retargeting of
// kitml_00001 onto the G1, written in G1's layout, then `check --robot g1` on the result: no joint
// limit, self-collision, ground penetration or floating finding (foot skating remains, README).
// Usage errors: --to g1 without --robot-mjcf, --robot-mjcf with another target.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "g1_fixtures.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim {
namespace {

using test::runCli;
using test::TempDir;

std::string kitml() { return std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml"; }

TEST(CliConvertG1, KitmlToG1ThenCheck) {
  TempDir dir;
  auto r = runCli("convert --from kit --to g1 --robot-mjcf " + test::g1SceneXml() + " " + kitml() + " " + dir / "g1.txt" + " --flags " +
                  dir / "flags.json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("generic retargeting"), std::string::npos) << r.out;
  const Motion out = readMotionText(dir / "g1.txt", test::g1Robot()->layout);
  EXPECT_EQ(out.frameCount(), 378);
  EXPECT_EQ(out.dof(), 35);
  const nlohmann::json flags = nlohmann::json::parse(std::ifstream(dir / "flags.json"));
  EXPECT_EQ(flags["to"], "g1");
  EXPECT_GT(flags["retarget"]["stance_frames"]["left"].get<int>(), 100);
  EXPECT_GT(flags["retarget"]["limb_ratios"]["hand_left"].get<double>(), 0.3);
  EXPECT_EQ(flags["retarget"]["passes"], 2);  // pins, then the foot plan
  EXPECT_EQ(flags["retarget"]["balance"]["applied"], false);
  EXPECT_GT(flags["retarget"]["balance"]["com_outside_after"].get<int>(), 100);  // what --balance would correct

  r = runCli("check --robot g1 --robot-mjcf " + test::g1SceneXml() + " " + dir / "g1.txt" + " --report " + dir / "check.json");
  EXPECT_NE(r.exit_code, 2) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(std::ifstream(dir / "check.json"));
  EXPECT_EQ(report["summary"]["JOINT_LIMIT"], 0);
  EXPECT_EQ(report["summary"]["GROUND_PENETRATION"], 0);
  EXPECT_EQ(report["summary"]["FLOATING"], 0);
  EXPECT_EQ(report["summary"]["FOOT_SKATING"], 0);  // the foot plan: pins, swing paths with 40 mm clearance
  EXPECT_EQ(report["summary"]["NONFINITE"], 0);
  EXPECT_EQ(report["summary"]["SELF_COLLISION"], 0);  // the reference pose's 0.25 rad shoulder abduction (g1.json)
  EXPECT_EQ(report["summary"]["JUMP"], 0);
  EXPECT_EQ(report["verdict"], "pass");
}

TEST(CliConvertG1, UsageErrors) {
  TempDir dir;
  auto r = runCli("convert --from kit --to g1 " + kitml() + " " + dir / "g1.txt");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("robot-mjcf"), std::string::npos) << r.err;
  r = runCli("convert --from kit --to mmm --robot-mjcf " + test::g1SceneXml() + " " + kitml() + " " + dir / "m.txt");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--robot-mjcf applies"), std::string::npos) << r.err;
  r = runCli("convert --from kit --to mmm --balance " + kitml() + " " + dir / "m.txt");
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--balance applies"), std::string::npos) << r.err;
}

}  // namespace
// `score --to g1`: the generic retargeting's segment errors, one entry per definition segment with
// the robot body; the arms of kitml_00001 within a few degrees (converters/robot_retarget/README.md).
TEST(CliScoreG1, KitmlSegmentsWithTheirRobotBodies) {
  const auto r = runCli("score --to g1 --robot-mjcf " + test::g1SceneXml() + " " + kitml() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["to"], "g1");
  EXPECT_EQ(j["frames"], 378);
  ASSERT_EQ(j["segments"].size(), 15u);
  EXPECT_EQ(j["segments"]["upper_arm_left"]["robot_body"], "left_shoulder_yaw_link");
  EXPECT_EQ(j["segments"]["upper_arm_left"]["mmm_body"], "LS");
  for (const char* arm : {"upper_arm_left", "upper_arm_right", "forearm_left", "forearm_right"})
    EXPECT_LT(j["segments"][arm]["orientation_error_deg"]["median"].get<double>(), 3.0) << arm;
  EXPECT_TRUE(j["hands"].empty());
}

TEST(CliScoreG1, RobotMjcfOnlyWithADefinition) {
  const auto r = runCli("score --to armar3 --robot-mjcf " + test::g1SceneXml() + " " + kitml());
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--robot-mjcf"), std::string::npos) << r.err;
}

}  // namespace mmmsim

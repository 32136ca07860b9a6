// mmmsim check end to end: exit codes (0 pass, 1 fail, 2 input/usage error), reports written only
// on success and atomically, --from mmm through f2, --model MJCF, --profile, --start, --margin.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "check_fixtures.hpp"
#include "cli_runner.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/motion_text.hpp"

using namespace mmmsim;
namespace fs = std::filesystem;
using mmmsim::test::TempDir;

namespace {
const fs::path kData = fs::path(MMMSIM_SOURCE_DIR) / "scenarios" / "data";

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(readWholeFile(path)); }
}  // namespace

TEST(CliCheck, PassingScenarioWritesBothReports) {
  TempDir d;
  const auto r = test::runCli("check " + (kData / "wave.json").string() + " --report " + (d / "r.json") + " --html " + (d / "r.html"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("PASS:", 0), 0u) << r.out;
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["robot"], "armar3");
  EXPECT_EQ(j["converted_from"], "mmm");
  EXPECT_GT(j["frames"].get<int>(), 1000);
  EXPECT_TRUE(j["violations"].empty());
  EXPECT_NE(readWholeFile(d / "r.html").find("<svg"), std::string::npos);
}

TEST(CliCheck, FailingScenarioExitsOneWithTheCollision) {
  TempDir d;
  const auto r = test::runCli("check " + (kData / "touch_head.json").string() + " --report " + (d / "r.json") + " --html " + (d / "r.html"));
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_EQ(r.out.rfind("FAIL:", 0), 0u);
  EXPECT_NE(r.out.find("SELF_COLLISION"), std::string::npos);
  EXPECT_NE(r.out.find("Hand_R"), std::string::npos);
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_GE(j["summary"]["SELF_COLLISION"].get<int>(), 1);
  const auto& v = j["violations"][0];
  EXPECT_EQ(v["code"], "SELF_COLLISION");
  EXPECT_EQ(v["geoms"].size(), 2u);
  EXPECT_LT(v["value"].get<double>(), 0);
  const std::string html = readWholeFile(d / "r.html");
  EXPECT_NE(html.find("Collision timeline"), std::string::npos);
  // Either the rendered picture is embedded or the page says why not.
  EXPECT_TRUE(html.find("data:image/png;base64,") != std::string::npos || html.find("No picture of the worst frame") != std::string::npos);
}

TEST(CliCheck, MmmTextFileConvertedOnTheFly) {
  TempDir d;
  ASSERT_EQ(test::runCli("scenario motion " + (kData / "fast_punch.json").string() + " --out " + (d / "punch.txt")).exit_code, 0);
  const auto r = test::runCli("check --robot armar3 --from mmm " + (d / "punch.txt") + " --report " + (d / "r.json"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["summary"]["VELOCITY_LIMIT"], 1);
  EXPECT_EQ(j["violations"][0]["joint"], "Elbow_R");
  // Without --from the file is read in the robot's layout: 53 numbers a frame do not fit 28.
  const auto wrong = test::runCli("check " + (d / "punch.txt"));
  EXPECT_EQ(wrong.exit_code, 2) << wrong.out;
}

TEST(CliCheck, InputErrorsExitTwoAndWriteNothing) {
  TempDir d;
  const std::string outs = " --report " + (d / "r.json") + " --html " + (d / "r.html");
  // Missing file, NaN in a file, unknown robot, unknown layout: exit 2, no report.
  writeFileAtomically(d / "nan.txt", "0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 0 nan 0\n");
  for (const std::string& args : {"check " + (d / "missing.txt"), "check " + (d / "nan.txt"), "check --robot hal9000 " + (d / "nan.txt"),
                                   "check --from klingon " + (d / "nan.txt")}) {
    const auto r = test::runCli(args + outs);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    EXPECT_FALSE(fs::exists(d / "r.json")) << args;
    EXPECT_FALSE(fs::exists(d / "r.html")) << args;
  }
  // An existing report stays as it was.
  writeFileAtomically(d / "r.json", "old");
  EXPECT_EQ(test::runCli("check " + (d / "nan.txt") + " --report " + (d / "r.json")).exit_code, 2);
  EXPECT_EQ(readWholeFile(d / "r.json"), "old");
  // Output over the input: usage error, input untouched.
  const std::string before = readWholeFile(d / "nan.txt");
  EXPECT_EQ(test::runCli("check " + (d / "nan.txt") + " --report " + (d / "nan.txt")).exit_code, 2);
  EXPECT_EQ(readWholeFile(d / "nan.txt"), before);
  EXPECT_EQ(test::runCli("check --report x.json").exit_code, 2);  // MOTION missing
}

TEST(CliCheck, AnyMjcfModelWithStartStateProfileAndMargin) {
  TempDir d;
  writeFileAtomically(d / "swing.xml", test::kSwingMjcf);
  const Motion m = test::gentleSwing(200);
  writeMotionText(d / "m.txt", m);
  auto r = test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --report " + (d / "r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(readJson(d / "r.json")["robot"], "swing");
  // A start state 0.1 rad away from frame 0.
  Motion start = test::gentleSwing(1);
  start.frames(0, 0) = 0.1;
  writeMotionText(d / "start.txt", start);
  r = test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --start " + (d / "start.txt"));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("START_STATE"), std::string::npos) << r.out;
  // A profile with a velocity limit the motion exceeds (yaw peaks at 0.4 rad/s).
  writeFileAtomically(d / "p.json", R"({"robot": "swing", "joints": {"yaw": {"velocity_limit": 0.3}}})");
  r = test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --profile " + (d / "p.json"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("VELOCITY_LIMIT"), std::string::npos) << r.out;
  writeFileAtomically(d / "bad_profile.json", R"({"robot": "swing", "joints": {"nope": {"velocity_limit": 0.3}}})");
  EXPECT_EQ(test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --profile " + (d / "bad_profile.json")).exit_code, 2);
  // In these 2 s the elbow reaches 0.36 rad of its ±2 rad range: a 1.7 rad margin makes that a
  // violation, 1.6 does not (hinge margins are radians, and no longer read as metres for the slide).
  r = test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --margin 1.7");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("JOINT_LIMIT 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" elbow "), std::string::npos) << r.out;
  EXPECT_EQ(test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --margin 1.6").exit_code, 0);
  // The slide reaches 113 mm of its ±0.5 m range: a 0.4 m slide margin makes that a violation.
  r = test::runCli("check --model " + (d / "swing.xml") + " " + (d / "m.txt") + " --margin-m 0.4");
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.out.find("JOINT_LIMIT 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(" slide "), std::string::npos) << r.out;
  EXPECT_EQ(test::runCli("check --model " + (d / "swing.xml") + " --robot armar3 " + (d / "m.txt")).exit_code, 2);
}

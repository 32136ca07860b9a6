// `mmmsim check --robot g1 --robot-mjcf scene.xml TRAJ`: exit 0 on a clean G1 trajectory, 1 on an
// injected ground violation (with its code in the JSON report), 2 with a clear message for a
// missing --robot-mjcf, a malformed definition file, or --model on a model with a free joint.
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

std::string g1Args() { return "--robot g1 --robot-mjcf " + test::g1SceneXml(); }

TEST(CliCheckG1, CleanPassesLiftedFailsWithFloating) {
  TempDir dir;
  Motion m = test::g1CleanMotion(11);
  writeMotionText(dir / "clean.txt", m);
  auto r = runCli("check " + g1Args() + " " + dir / "clean.txt" + " --report " + dir / "clean.json");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS"), std::string::npos) << r.out;
  const nlohmann::json clean = nlohmann::json::parse(std::ifstream(dir / "clean.json"));
  EXPECT_EQ(clean["robot"], "g1");
  EXPECT_EQ(clean["summary"]["FLOATING"], 0);
  EXPECT_EQ(clean["joints"][0]["name"], "base_x");
  EXPECT_EQ(clean["joints"][0]["unit"], "mm");

  for (int k = 50; k < 200; ++k) m.frames(k, test::g1Column("base_z")) += 300.0;  // 1.5 s in the air
  writeMotionText(dir / "lifted.txt", m);
  r = runCli("check " + g1Args() + " " + dir / "lifted.txt" + " --report " + dir / "lifted.json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_NE(r.out.find("FLOATING"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "lifted.json"));
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["summary"]["FLOATING"], 1);
  ASSERT_EQ(j["violations"].size(), 1u);
  EXPECT_EQ(j["violations"][0]["code"], "FLOATING");
  EXPECT_EQ(j["violations"][0]["frame_first"], 50);
  EXPECT_EQ(j["violations"][0]["frame_last"], 199);
  EXPECT_EQ(j["violations"][0]["unit"], "ms");
}

TEST(CliCheckG1, SkatingReportNamesTheFootSite) {
  TempDir dir;
  Motion m = test::g1CleanMotion(12);
  for (int k = 100; k < m.frameCount(); ++k)
    m.frames.row(k) = test::g1MoveFoot(m.frames.row(k).transpose(), "right", {0.05 * std::min(1.0, (k - 99) / 20.0), 0, 0}).transpose();
  writeMotionText(dir / "skate.txt", m);
  const auto r = runCli("check " + g1Args() + " " + dir / "skate.txt" + " --report " + dir / "skate.json");
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "skate.json"));
  ASSERT_EQ(j["violations"].size(), 1u) << j.dump();
  EXPECT_EQ(j["violations"][0]["code"], "FOOT_SKATING");
  EXPECT_EQ(j["violations"][0]["site"], "right_foot");
  EXPECT_EQ(j["violations"][0]["unit"], "mm");
  EXPECT_NE(r.out.find("right_foot"), std::string::npos) << r.out;
}

TEST(CliCheckG1, InputErrorsExit2WithAClearMessage) {
  TempDir dir;
  writeMotionText(dir / "clean.txt", test::g1CleanMotion(13, 50, 1));
  auto r = runCli("check --robot g1 " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--robot g1 needs --robot-mjcf PATH"), std::string::npos) << r.err;

  std::ofstream(dir / "bad.json") << R"({"robot": "x", "mjcf": {"source": "user"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}, "feet": 3})";
  r = runCli("check --robot " + dir / "bad.json" + " --robot-mjcf " + test::g1SceneXml() + " " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(dir / "bad.json" + ": feet must be a non-empty array"), std::string::npos) << r.err;

  r = runCli("check --robot g1 --robot-mjcf " + dir / "missing.xml" + " " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("missing.xml"), std::string::npos) << r.err;

  // g1.xml alone has no floor (and no contact pairs): the message says which file is wanted.
  r = runCli("check --robot g1 --robot-mjcf " + std::string(MMMSIM_SHARED_DIR) + "/data/robots/unitree_g1/g1.xml " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("models/robots/g1.json: floor.geom 'floor' is not in the model (--robot-mjcf: the scene.xml"), std::string::npos) << r.err;

  r = runCli("check --robot armar3 --robot-mjcf " + test::g1SceneXml() + " " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--robot-mjcf does not apply"), std::string::npos) << r.err;

  r = runCli("check --model " + test::g1SceneXml() + " " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("a floating base needs a robot definition"), std::string::npos) << r.err;

  // A trajectory in the wrong layout (ARMAR-III's 27 + 1 numbers per frame) names the file.
  std::ofstream(dir / "short.txt") << "1 2 3 4\n";
  r = runCli("check " + g1Args() + " " + dir / "short.txt");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("short.txt"), std::string::npos) << r.err;
}

TEST(CliCheckG1, ADefinitionFileWorksLikeTheShippedOne) {
  TempDir dir;
  std::ifstream in(std::string(MMMSIM_SOURCE_DIR) + "/models/robots/g1.json");
  std::ofstream(dir / "my_g1.json") << in.rdbuf();
  writeMotionText(dir / "clean.txt", test::g1CleanMotion(14, 50, 1));
  const auto r = runCli("check --robot " + dir / "my_g1.json" + " --robot-mjcf " + test::g1SceneXml() + " " + dir / "clean.txt");
  EXPECT_EQ(r.exit_code, 0) << r.out << r.err;
}

}  // namespace
}  // namespace mmmsim

// `mmmsim adapt --robot g1 --robot-mjcf scene.xml`: the generic retargeting inside adapt's
// pipeline. A scenario comes out passing `check --robot g1` with the same settings, with the
// score against the MMM and the feet in the report; an unsatisfiable one (hands clapping into each
// other) writes nothing and names the pair; a missing --robot-mjcf is a usage error (exit 2).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "g1_fixtures.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;
using mmmsim::test::TempDir;

namespace {
const std::string kScenarios = MMMSIM_SOURCE_DIR "/scenarios/data/";
std::string g1Args() { return "--robot g1 --robot-mjcf " + mmmsim::test::g1SceneXml(); }
std::string kitml() { return std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml"; }
nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(std::ifstream(path)); }
}  // namespace

TEST(CliAdaptG1, ScenarioComesOutPassingTheCheck) {
  TempDir d("mmmsim_adapt_g1");
  const auto r = runCli("adapt " + g1Args() + " " + kScenarios + "wave.json --out " + (d / "traj.txt") + " --report " + (d / "r.json") + " --html " +
                        (d / "r.html") + " --no-picture");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS adapt on g1"), std::string::npos) << r.out;
  const auto after = runCli("check " + g1Args() + " " + (d / "traj.txt") + " --report " + (d / "check.json"));
  EXPECT_EQ(after.exit_code, 0) << after.out;
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["robot"], "g1");
  EXPECT_EQ(j["converter"], "generic retargeting");
  EXPECT_EQ(j["output_check"]["frames"], readJson(d / "check.json")["frames"]);
  EXPECT_FALSE(j.contains("deviation")) << "the f2 deviation block is ARMAR-III's";
  ASSERT_EQ(j["score"]["segments"].size(), 15u);  // every segment of models/robots/g1.json
  for (const auto& s : j["score"]["segments"]) {
    EXPECT_GE(s["deg"]["median"].get<double>(), 0.0);
    EXPECT_LT(s["deg"]["median"].get<double>(), 20.0) << s.dump();
  }
  ASSERT_EQ(j["feet"].size(), 2u);
  for (const auto& f : j["feet"]) {
    EXPECT_GT(f["lowest_mm"].get<double>(), -5.0) << f.dump();  // GROUND_PENETRATION's tolerance
    EXPECT_LT(f["stance_slip_max_mm"].get<double>(), 20.0) << f.dump();
  }
  EXPECT_GT(j["stages"]["retarget"]["stance_frames"]["left"].get<int>(), 0);
  std::ifstream html(d / "r.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("Segments against the MMM motion"), std::string::npos);
  EXPECT_NE(page.find("Feet in the output"), std::string::npos);
}

// clap drives the hands into each other (on ARMAR-III its expected verdict is SELF_COLLISION);
// the retargeting's self-distance term keeps them apart at the frames, and adapt (its settling of
// the smoothed path, or a round with a larger buffer) clears what the check finds between frames.
TEST(CliAdaptG1, ClappingHandsAreKeptApart) {
  TempDir d("mmmsim_adapt_g1");
  const auto r = runCli("adapt " + g1Args() + " " + kScenarios + "clap.json --out " + (d / "traj.txt") + " --report " + (d / "r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["input_check"]["counts"].value("SELF_COLLISION", 0), 1) << "the direct conversion, between two frames: " << j["input_check"].dump();
  EXPECT_EQ(j["output_check"]["counts"].value("SELF_COLLISION", 0), 0) << j["output_check"].dump();
  EXPECT_EQ(runCli("check " + g1Args() + " " + (d / "traj.txt")).exit_code, 0);
}

TEST(CliAdaptG1, UnsatisfiableWritesNothingAndSaysWhat) {
  TempDir d("mmmsim_adapt_g1");
  // One round only: kitml_00001's walk at its own speed asks more torque of G1's hips than its
  // motors have and moves the centre of pressure off the feet; no second round may slow it down.
  // (The clapping hands this test used before are now kept apart within the first round.)
  const auto r = runCli("adapt " + g1Args() + " --dynamics " + kitml() + " --max-rounds 1 --out " + (d / "traj.txt") + " --report " + (d / "r.json"));
  ASSERT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_FALSE(fs::exists(d / "traj.txt"));
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["verdict"], "fail");
  ASSERT_FALSE(j["unresolved"].empty());
  bool torque = false;
  for (const auto& u : j["unresolved"]) {
    const std::string code = u["code"];
    EXPECT_TRUE(code == "TORQUE_LIMIT" || code == "BALANCE") << u.dump();
    if (code != "TORQUE_LIMIT") continue;
    torque = true;
    EXPECT_NE(u["subject"].get<std::string>().find("_joint"), std::string::npos) << u.dump();
  }
  EXPECT_TRUE(torque) << j["unresolved"].dump();
  EXPECT_NE(r.out.find("unresolved: "), std::string::npos) << r.out;
}

// The acceptance's real capture: kitml_00001's walk, adapted with --dynamics, passes
// `check --robot g1 --dynamics` (after the uniform slow-down rounds: ×16 when this was written).
TEST(CliAdaptG1, KitmlWalkPassesTheDynamicsCheck) {
  TempDir d("mmmsim_adapt_g1");
  const auto r = runCli("adapt " + g1Args() + " --dynamics " + kitml() + " --out " + (d / "traj.txt") + " --report " + (d / "r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = readJson(d / "r.json");
  EXPECT_GT(j["input_check"]["counts"].value("TORQUE_LIMIT", 0), 0) << "the direct conversion is not feasible";
  const double stretch = j["stages"]["timing"]["stretch"].get<double>();
  EXPECT_GT(stretch, 2.0);
  EXPECT_LE(stretch, 23.0);
  EXPECT_DOUBLE_EQ(j["stages"]["timing"]["dynamics_stretch"].get<double>(), j["rounds"].back()["dynamics_stretch"].get<double>());
  for (const auto& f : j["feet"]) {
    EXPECT_GT(f["lowest_mm"].get<double>(), -5.0) << f.dump();
    EXPECT_LT(f["stance_slip_max_mm"].get<double>(), 20.0) << f.dump();
  }
  const auto c = runCli("check " + g1Args() + " --dynamics " + (d / "traj.txt") + " --report " + (d / "check.json"));
  EXPECT_EQ(c.exit_code, 0) << c.out;
  const auto cj = readJson(d / "check.json");
  EXPECT_LT(cj["dynamics"]["peak_torque_ratio"].get<double>(), 1.0);
}

// With --dynamics: the direct conversion of the bow fails BALANCE (the per-frame solves' small
// steps are large accelerations at 100 Hz); adapt's output passes `check --robot g1 --dynamics`.
TEST(CliAdaptG1, BowPassesTheDynamicsCheck) {
  TempDir d("mmmsim_adapt_g1");
  const auto r = runCli("adapt " + g1Args() + " --dynamics " + kScenarios + "bow.json --out " + (d / "traj.txt") + " --report " + (d / "r.json"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const auto j = readJson(d / "r.json");
  EXPECT_GT(j["input_check"]["counts"].value("BALANCE", 0), 0) << j["input_check"].dump();
  const auto c = runCli("check " + g1Args() + " --dynamics " + (d / "traj.txt") + " --report " + (d / "check.json"));
  EXPECT_EQ(c.exit_code, 0) << c.out;
  const auto cj = readJson(d / "check.json");
  ASSERT_TRUE(cj.contains("dynamics")) << cj.dump().substr(0, 400);
  EXPECT_LT(cj["dynamics"]["peak_torque_ratio"].get<double>(), 1.0);
}

TEST(CliAdaptG1, DefinitionRobotNeedsItsMjcf) {
  TempDir d("mmmsim_adapt_g1");
  const auto r = runCli("adapt --robot g1 " + kScenarios + "wave.json --out " + (d / "traj.txt"));
  EXPECT_EQ(r.exit_code, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("--robot-mjcf"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d / "traj.txt"));
}

// `mmmsim adapt` end to end: a real KIT capture comes out as a trajectory that passes `mmmsim check`
// with the same settings, with its JSON and HTML reports; what check rejects as input, adapt rejects
// the same way (exit 2, nothing written); an unsatisfiable request writes no trajectory.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;
using mmmsim::test::TempDir;

namespace {
const std::string kKit = MMMSIM_SHARED_DIR "/data/external/mmm/kitml_00001_mmm.xml";
nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(std::ifstream(path)); }
}  // namespace

TEST(CliAdapt, RealKitCaptureComesOutPassingTheCheck) {
  TempDir d("mmmsim_adapt");
  const auto before = runCli("check " + kKit);
  ASSERT_EQ(before.exit_code, 1) << "f2's output of the raw capture fails: " << before.out;
  const auto r = runCli("adapt " + kKit + " --out " + (d / "traj.txt") + " --report " + (d / "r.json") + " --html " + (d / "r.html") + " --no-picture");
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("PASS adapt"), std::string::npos) << r.out;
  const auto after = runCli("check " + (d / "traj.txt") + " --report " + (d / "check.json"));
  EXPECT_EQ(after.exit_code, 0) << after.out;
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["input_check"]["verdict"], "fail");
  EXPECT_EQ(j["output_check"]["verdict"], "pass");
  EXPECT_EQ(j["output_check"]["frames"], readJson(d / "check.json")["frames"]);
  EXPECT_GT(j["stages"]["timing"]["stretch"].get<double>(), 1.0);
  EXPECT_EQ(j["deviation"]["segments"].size(), 10u);
  EXPECT_TRUE(j["unresolved"].empty());
  std::ifstream html(d / "r.html");
  const std::string page((std::istreambuf_iterator<char>(html)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("adapt: <span class=\"pass\">PASS"), std::string::npos);
  EXPECT_NE(page.find("Clearance timeline"), std::string::npos);
  EXPECT_GT(std::count(page.begin(), page.end(), '<'), 1000) << "plots of every joint";
}

TEST(CliAdapt, KeepModeKeepsTheTimestamps) {
  TempDir d("mmmsim_adapt_keep");
  const auto r = runCli("adapt " + kKit + " --timing keep --out " + (d / "traj.txt"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  EXPECT_EQ(runCli("check " + (d / "traj.txt")).exit_code, 0);
  EXPECT_EQ(runCli("info " + (d / "traj.txt") + " --layout armar3").out.find("378 frames") != std::string::npos, true);
}

TEST(CliAdapt, BadInputIsRejectedLikeCheckAndNothingIsWritten) {
  TempDir d("mmmsim_adapt_bad");
  {
    std::ofstream bad(d / "bad.txt");
    bad << "1 2 3 nan\n";
  }
  for (const std::string& input : {d / "bad.txt", d / "missing.txt", std::string(MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d")}) {
    const auto c = runCli("check --from mmm " + input);
    const auto a = runCli("adapt " + input + " --out " + (d / "traj.txt") + " --report " + (d / "r.json"));
    EXPECT_EQ(c.exit_code, 2) << input;
    EXPECT_EQ(a.exit_code, 2) << input << a.out << a.err;
    EXPECT_FALSE(a.err.empty());
    EXPECT_FALSE(fs::exists(d / "traj.txt"));
    EXPECT_FALSE(fs::exists(d / "r.json"));
  }
  EXPECT_NE(runCli("adapt " + std::string(MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d") + " --out " + (d / "t.txt")).err.find("mmmsim fit"),
            std::string::npos);
  EXPECT_EQ(runCli("adapt " + kKit + " --out " + (d / "t.txt") + " --timing fast").exit_code, 2);
  EXPECT_EQ(runCli("adapt " + kKit + " --out " + kKit).exit_code, 2) << "never over the input";
  EXPECT_FALSE(fs::exists(d / "t.txt"));
}

TEST(CliAdapt, AnUnsatisfiableStartStateWritesTheReportButNoTrajectory) {
  TempDir d("mmmsim_adapt_start");
  {
    std::ofstream start(d / "start.txt");
    for (int j = 0; j < 27; ++j) start << (j < 3 ? "0 " : "0.3 ");
    start << "0\n";
  }
  const auto r = runCli("adapt " + std::string(MMMSIM_SOURCE_DIR "/scenarios/data/wave.json") + " --start " + (d / "start.txt") + " --out " +
                        (d / "traj.txt") + " --report " + (d / "r.json"));
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  EXPECT_FALSE(fs::exists(d / "traj.txt"));
  const auto j = readJson(d / "r.json");
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["output"], nullptr);
  ASSERT_FALSE(j["unresolved"].empty());
  EXPECT_EQ(j["unresolved"][0]["code"], "START_STATE");
}

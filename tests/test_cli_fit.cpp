// mmmsim fit end to end: usage/input errors (exit 2, nothing written) and a short fit of
// cmu_01_01.c3d with a JSON report.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;

namespace {
const std::string kCmu = MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d";
fs::path tmp(const std::string& name) { return fs::temp_directory_path() / ("mmmsim_fit_" + std::to_string(::getpid()) + "_" + name); }
}  // namespace

TEST(CliFit, BadArgumentsExitTwoAndWriteNothing) {
  const fs::path out = tmp("bad.txt");
  EXPECT_EQ(runCli("fit " + kCmu + " --markerset nosuchset --out " + out.string()).exit_code, 2);
  EXPECT_EQ(runCli("fit " + kCmu + " --markerset cmu --frames 5:10 --out " + out.string()).exit_code, 2);
  EXPECT_EQ(runCli("fit " + kCmu + " --markerset cmu --frames abc --out " + out.string()).exit_code, 2);
  EXPECT_EQ(runCli("fit /nonexistent.c3d --markerset cmu --out " + out.string()).exit_code, 2);
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliFit, ShortFitWritesMotionAndReport) {
  const fs::path out = tmp("motion.txt"), report = tmp("fit.json");
  const auto r = runCli("fit " + kCmu + " --markerset cmu --frames 40:159 --quiet --out " + out.string() + " --report " + report.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  std::ifstream in(report);
  const nlohmann::json j = nlohmann::json::parse(in);
  EXPECT_EQ(j["frames_fitted"], 120);
  EXPECT_EQ(j["frames"].size(), 120u);
  EXPECT_EQ(j["frames"][0]["frame"], 40);
  EXPECT_LT(j["summary"]["rms_mm"]["median"].get<double>(), 20.0);
  EXPECT_EQ(j["markers"].size(), 41u);
  // 120 frames × 53 numbers.
  std::ifstream m(out);
  int count = 0;
  for (double v; m >> v;) ++count;
  EXPECT_EQ(count, 120 * 53);
  fs::remove(out);
  fs::remove(report);
}

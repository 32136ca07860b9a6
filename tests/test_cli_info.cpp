// `mmmsim info` end to end: counts on a good file, exit 2 with file:line:col on bad ones.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;

namespace {
fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("mmmsim_info_" + name);
  std::ofstream(p) << text;
  return p;
}
std::string frameLine(double t) {
  std::string s;
  for (int i = 0; i < 52; ++i) s += std::to_string(0.01 * i) + " ";
  return s + std::to_string(t) + "\n";
}
}  // namespace

TEST(CliInfo, CountsFramesOfA53NumberPerLineFile) {
  std::string text;
  for (int f = 0; f < 120; ++f) text += frameLine(f * 10.0);
  const auto p = writeTemp("good.txt", text);
  const auto r = runCli("info " + p.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["frames"], 120);
  EXPECT_EQ(j["dof"], 52);
  EXPECT_DOUBLE_EQ(j["duration_ms"].get<double>(), 1190.0);
  EXPECT_NEAR(j["rate_hz"].get<double>(), 100.0, 1e-9);
  EXPECT_TRUE(j["regular"].get<bool>());
  EXPECT_DOUBLE_EQ(j["joints"]["RAy_joint"]["max"].get<double>(), 0.51);
}

TEST(CliInfo, TextOutputNamesTheLayout) {
  const auto p = writeTemp("text.txt", frameLine(0) + frameLine(5));
  const auto r = runCli("info " + p.string());
  ASSERT_EQ(r.exit_code, 0);
  EXPECT_NE(r.out.find("layout mmm (52 DoF), 2 frames"), std::string::npos) << r.out;
}

TEST(CliInfo, MalformedFilesExitTwoWithLocation) {
  struct Case { std::string name, text, expected; };
  const std::vector<Case> cases = {
      {"nonnumeric.txt", frameLine(0) + "x" + frameLine(10).substr(4), ":2:1: expected a number"},
      {"nan.txt", "nan " + frameLine(0).substr(5), ":1:1: non-finite value 'nan'"},
      {"short.txt", frameLine(0) + "1 2 3\n", ":2:1: incomplete frame: 1 complete frames"},
      {"time.txt", frameLine(10) + frameLine(10), "timestamps must increase"},
      {"empty.txt", "", "empty motion file"},
  };
  for (const Case& c : cases) {
    const auto p = writeTemp(c.name, c.text);
    const auto r = runCli("info " + p.string());
    EXPECT_EQ(r.exit_code, 2) << c.name;
    EXPECT_NE(r.err.find(p.string() + c.expected.substr(0, c.expected[0] == ':' ? std::string::npos : 0)), std::string::npos)
        << c.name << ": " << r.err;
    EXPECT_NE(r.err.find(c.expected), std::string::npos) << c.name << ": " << r.err;
  }
}

TEST(CliInfo, UsageErrorsExitTwo) {
  EXPECT_EQ(runCli("info").exit_code, 2);
  EXPECT_EQ(runCli("info x.txt --layout nosuch").exit_code, 2);
  EXPECT_EQ(runCli("nosuchcommand").exit_code, 2);
  EXPECT_EQ(runCli("--help").exit_code, 0);
  const auto v = runCli("--version");
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_NE(v.out.find("mmmsim 0."), std::string::npos);
}

// A BVH file: info says which skeleton mapping it chose, and why; an unmappable one is still
// described, with the joints the nearest mapping lacks.
TEST(CliInfo, BvhNamesTheDetectedSkeletonMapping) {
  const fs::path cmu = fs::path(MMMSIM_SHARED_DIR) / "data/external/bvh/cmu_131_01.bvh";
  auto r = runCli("info " + cmu.string() + " --json");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["bvh"]["mapping"], "cmu");
  EXPECT_EQ(j["bvh"]["mapping_detected"], true);
  r = runCli("info " + cmu.string() + " --bvh-mapping cmu");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("BVH → MMM: skeleton mapping 'cmu' (given)"), std::string::npos) << r.out;

  // The same file with its forearms renamed: no mapping fits.
  std::ifstream in(cmu);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  for (const std::string from : {"JOINT LeftElbow", "JOINT RightElbow"}) text.replace(text.find(from), from.size(), from + "X");
  const auto p = writeTemp("elbow_x.bvh", text);
  r = runCli("info " + p.string());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("the nearest, 'cmu', needs LeftElbow, RightElbow"), std::string::npos) << r.out;
  r = runCli("convert --from bvh --to mmm " + p.string() + " " + (fs::temp_directory_path() / "mmmsim_info_elbow_x.txt").string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(p.string() + ": no built-in skeleton mapping fits"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(fs::temp_directory_path() / "mmmsim_info_elbow_x.txt"));
}

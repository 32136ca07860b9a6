// `mmmsim info` on BVH: both real files (facts of SOURCES.md), a skeleton no mapping fits, and
// malformed files → exit 2 with file and line.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;

namespace {
const fs::path kBvhDir = fs::path(MMMSIM_SHARED_DIR) / "data/external/bvh";
fs::path writeTemp(const std::string& name, const std::string& text) {
  const fs::path p = fs::temp_directory_path() / ("mmmsim_bvhcli_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(p, std::ios::binary) << text;
  return p;
}
}  // namespace

TEST(BvhCli, InfoReadsBothRealFiles) {
  struct Expect {
    const char* file;
    int joints, end_sites, channels, frames;
    double frame_time;
    const char* mapping;
  };
  for (const Expect& e : {Expect{"cmu_131_01.bvh", 31, 7, 96, 994, 0.0083333, "cmu"},
                          Expect{"threejs_pirouette.bvh", 43, 14, 132, 592, 0.00833333, "threejs"}}) {
    const auto r = runCli("info " + (kBvhDir / e.file).string() + " --json");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const auto j = nlohmann::json::parse(r.out);
    EXPECT_EQ(j["format"], "bvh");
    EXPECT_EQ(j["bvh"]["joints"], e.joints) << e.file;
    EXPECT_EQ(j["bvh"]["end_sites"], e.end_sites) << e.file;
    EXPECT_EQ(j["bvh"]["channels"], e.channels) << e.file;
    EXPECT_EQ(j["bvh"]["frames"], e.frames) << e.file;
    EXPECT_EQ(j["bvh"]["frame_time_s"].get<double>(), e.frame_time) << e.file;
    EXPECT_EQ(j["frames"], e.frames) << e.file;  // the MMM motion it converts to
    EXPECT_NEAR(j["rate_hz"].get<double>(), 1.0 / e.frame_time, 1e-6) << e.file;
    EXPECT_NE(r.err.find(std::string("mapping '") + e.mapping + "'"), std::string::npos) << r.err;
  }
}

TEST(BvhCli, SkeletonWithoutAMappingShowsTheBvhOnly) {
  const auto p = writeTemp("lone.bvh", "HIERARCHY\nROOT Pelvis\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 10 0\n }\n}\nMOTION\nFrames: 1\nFrame Time: 0.04\n1 2 3\n");
  const auto r = runCli("info " + p.string() + " --json");
  fs::remove(p);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["mmm"].is_null());
  EXPECT_EQ(j["bvh"]["joints"], 1);
  EXPECT_EQ(j["bvh"]["frame_time_s"].get<double>(), 0.04);
}

TEST(BvhCli, MalformedBvhExitsTwoWithFileAndLine) {
  const auto truncated = writeTemp("truncated.bvh", "HIERARCHY\r\nROOT Hips\r\n{\r\n OFFSET 0 0 0\r\n CHANNELS 3 Zrotation Xrotation Yrotation\r\n");
  auto r = runCli("info " + truncated.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(truncated.string() + ":6:1: unexpected end of file inside joint Hips"), std::string::npos) << r.err;
  fs::remove(truncated);
  const auto counts = writeTemp("counts.bvh", "HIERARCHY\nROOT Hips\n{\n OFFSET 0 0 0\n CHANNELS 3 Zrotation Xrotation Yrotation\n End Site\n {\n  OFFSET 0 1 0\n }\n}\nMOTION\nFrames: 2\nFrame Time: .0083333\n1 2 3\n1 2\n");
  r = runCli("info " + counts.string());
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find(counts.string() + ":15: motion line of frame 1 has 2 values, the HIERARCHY declares 3 channels"), std::string::npos) << r.err;
  fs::remove(counts);
  // A mapping that names joints the file lacks.
  r = runCli("info " + (kBvhDir / "cmu_131_01.bvh").string() + " --bvh-mapping threejs");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("names BVH joint 'hip'"), std::string::npos) << r.err;
}

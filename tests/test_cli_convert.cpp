// mmmsim convert end to end: the format table, chaining through the MMM, the flags file,
// --clamp, and usage/input errors (exit 2, nothing written).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/armar3_model.hpp"

using namespace mmmsim;
using mmmsim::test::CliResult;
using mmmsim::test::runCli;
using mmmsim::test::TempDir;
namespace fs = std::filesystem;

namespace {

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

nlohmann::json readJson(const std::string& path) {
  std::ifstream in(path);
  return nlohmann::json::parse(in);
}

// An MMM motion: arms slightly out (within ARMAR's shoulder range), a wave of the right elbow,
// frame 2 with the torso twisted beyond ARMAR's hip yaw.
Motion sampleMmm() {
  Motion m(mmmLayout(), 4);
  const JointLayout& L = *mmmLayout();
  for (int f = 0; f < 4; ++f) {
    m.timestamps_ms[static_cast<size_t>(f)] = 10.0 * f;
    m.frames(f, 0) = 100.0 * f;
    m.frames(f, 2) = 927.5;
    m.frames(f, L.at("LS").offset + 2) = 0.2;
    m.frames(f, L.at("RS").offset + 2) = -0.2;
    m.frames(f, L.at("RE").offset) = 0.5 + 0.2 * f;
  }
  m.frames(2, L.at("VT6").offset + 1) = 1.2;  // 69° twist: the hip yaw reaches 45°
  return m;
}

}  // namespace

TEST(CliConvert, HmcToMmmAndBack) {
  TempDir dir;
  write(dir.file("in.hmc"), "1 2 3 0.1 0.2 0.3 0.4 0.5 0.6 1.0 -0.4 -0.5 -0.6 1.1 0\n"
                            "2 3 4 0.1 0.2 0.3 0.4 0.5 0.6 1.0 -0.4 -0.5 -0.6 1.1 10\n");
  CliResult r = runCli("convert --from hmc --to mmm " + dir.file("in.hmc") + " " + dir.file("out.mmm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Motion mmm = readMotionText(dir.file("out.mmm"), mmmLayout());
  EXPECT_EQ(mmm.frameCount(), 2);
  EXPECT_EQ(mmm.frames(0, mmmLayout()->at("LE").offset), 1.0);
  EXPECT_EQ(mmm.frames(1, 0), 2.0);
  r = runCli("convert --from mmm --to hmc " + dir.file("out.mmm") + " " + dir.file("back.hmc"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Motion back = readMotionText(dir.file("back.hmc"), hmcLayout());
  const Motion in = readMotionText(dir.file("in.hmc"), hmcLayout());
  EXPECT_LT((back.frames - in.frames).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(CliConvert, MmmToArmarMarksAndClampsWithFlags) {
  TempDir dir;
  writeMotionText(dir.file("in.mmm"), sampleMmm());
  CliResult r = runCli("convert --from mmm --to armar3 " + dir.file("in.mmm") + " " + dir.file("out.armar") + " --flags " +
                       dir.file("flags.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("1 marked"), std::string::npos) << r.out;
  EXPECT_EQ(readMotionText(dir.file("out.armar"), models::armar3Layout()).frameCount(), 4);
  nlohmann::json j = readJson(dir.file("flags.json"));
  EXPECT_EQ(j["frames"], 4);
  EXPECT_EQ(j["marked_frames"], 1);
  EXPECT_EQ(j["clamped_joints"], 0);
  ASSERT_EQ(j["notes"].size(), 1u);
  EXPECT_EQ(j["notes"][0]["frame"], 2);
  EXPECT_EQ(j["notes"][0]["stage"], "f2");
  EXPECT_EQ(j["notes"][0]["out_of_limits"][0]["joint"], "Hip_Yaw");

  r = runCli("convert --from mmm --to armar3 --clamp " + dir.file("in.mmm") + " " + dir.file("clamped.armar") + " --flags " +
             dir.file("flags2.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("clamped"), std::string::npos) << r.out;
  j = readJson(dir.file("flags2.json"));
  EXPECT_EQ(j["clamped_joints"], 1);
  EXPECT_EQ(j["notes"][0]["clamped"][0]["joint"], "Hip_Yaw");
  EXPECT_NEAR(j["notes"][0]["clamped"][0]["clamped_to_rad"].get<double>(), M_PI / 4, 1e-12);

  // Back to the MMM: the ARMAR trajectory shown on the human model.
  r = runCli("convert --from armar3 --to mmm " + dir.file("out.armar") + " " + dir.file("back.mmm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readMotionText(dir.file("back.mmm"), mmmLayout()).frameCount(), 4);
}

TEST(CliConvert, Task6dToMmmWithTorsoAndSide) {
  TempDir dir;
  writeMotionText(dir.file("torso.mmm"), sampleMmm());
  // Left hand in front of the left shoulder (reachable), then 2 m away (unreachable).
  write(dir.file("hand.txt"), "-190 300 1300 0 0 0 0\n-190 300 1250 0 0 0 10\n-190 2300 1300 0 0 0 20\n-190 350 1200 0 0 0 30\n");
  CliResult r = runCli("convert --from task6d --to mmm --side left --torso " + dir.file("torso.mmm") + " " + dir.file("hand.txt") + " " +
                       dir.file("out.mmm") + " --flags " + dir.file("flags.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = readJson(dir.file("flags.json"));
  ASSERT_GE(j["notes"].size(), 1u);
  bool unreachable_seen = false;
  for (const auto& n : j["notes"])
    if (n["frame"] == 2) {
      EXPECT_EQ(n["stage"], "f3");
      EXPECT_FALSE(n["reachable"].get<bool>());
      EXPECT_GT(n["position_error_mm"].get<double>(), 1000);
      unreachable_seen = true;
    }
  EXPECT_TRUE(unreachable_seen);
  // Chaining: task6d → MMM → ARMAR-III in one call.
  r = runCli("convert --from task6d --to armar3 --side left " + dir.file("hand.txt") + " " + dir.file("out.armar"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("f3"), std::string::npos);
  EXPECT_NE(r.out.find("f2"), std::string::npos);
}

TEST(CliConvert, UsageAndInputErrorsExitTwoAndWriteNothing) {
  TempDir dir;
  writeMotionText(dir.file("in.mmm"), sampleMmm());
  const std::string out = dir.file("out.txt");
  EXPECT_EQ(runCli("convert --from nope --to mmm " + dir.file("in.mmm") + " " + out).exit_code, 2);
  EXPECT_EQ(runCli("convert --from mmm --to task6d " + dir.file("in.mmm") + " " + out).exit_code, 2);
  EXPECT_EQ(runCli("convert --from mmm --to mmm " + dir.file("in.mmm") + " " + dir.file("in.mmm")).exit_code, 2);
  EXPECT_EQ(runCli("convert --from mmm --to mmm --clamp " + dir.file("in.mmm") + " " + out).exit_code, 2);
  EXPECT_EQ(runCli("convert --from mmm --to armar3 --side left " + dir.file("in.mmm") + " " + out).exit_code, 2);
  write(dir.file("bad.hmc"), "1 2 3 nan 0 0 0 0 0 0 0 0 0 0 0\n");
  const CliResult r = runCli("convert --from hmc --to mmm " + dir.file("bad.hmc") + " " + out);
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.hmc:1:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out));
}

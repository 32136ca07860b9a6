// mmmsim convert with the formats of others: KIT MMM XML and BVH through the MMM, on the real
// captures in shared/data/external (kitml_00001, cmu_131_01), chained onto ARMAR-III and checked.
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
namespace fs = std::filesystem;

namespace {

const std::string kKit = std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml";
const std::string kBvh = std::string(MMMSIM_SHARED_DIR) + "/data/external/bvh/cmu_131_01.bvh";

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

class CliConvertFormats : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("mmmsim_convert_formats_" + std::to_string(::getpid()) + "_" +
                                        ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

}  // namespace

TEST_F(CliConvertFormats, KitToKitIsLosslessThroughTheMmm) {
  ASSERT_EQ(runCli("convert --from kit --to mmm " + kKit + " " + file("a.mmm")).exit_code, 0);
  const CliResult r = runCli("convert --from kit --to kit " + kKit + " " + file("b.xml"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  ASSERT_EQ(runCli("convert --from kit --to mmm " + file("b.xml") + " " + file("c.mmm")).exit_code, 0);
  const Motion a = readMotionText(file("a.mmm"), mmmLayout());
  const Motion c = readMotionText(file("c.mmm"), mmmLayout());
  EXPECT_EQ(a.frameCount(), 378);
  EXPECT_EQ(a.timestamps_ms, c.timestamps_ms);
  // Bit-identical but for the root rotation, which is re-decomposed (KIT roll-pitch-yaw ↔ the MMM's
  // X'Z'Y'; converters/kitxml/README.md) and so exact only to round-off.
  const int rt = mmmLayout()->at("RT").offset;
  EXPECT_TRUE(a.frames.leftCols(rt) == c.frames.leftCols(rt)) << "root translation changed";
  EXPECT_TRUE(a.frames.rightCols(52 - rt - 3) == c.frames.rightCols(52 - rt - 3)) << "joint angles changed";
  EXPECT_LT((a.frames.middleCols(rt, 3) - c.frames.middleCols(rt, 3)).cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_NE(r.err.find("dropped"), std::string::npos) << "the dropped KIT joints are named in a warning";
}

TEST_F(CliConvertFormats, KitOntoArmarThenCheckRunsEndToEnd) {
  CliResult r = runCli("convert --from kit --to armar3 " + kKit + " " + file("k.armar3") + " --flags " + file("flags.json"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readMotionText(file("k.armar3"), models::armar3Layout()).frameCount(), 378);
  std::ifstream flags_in(file("flags.json"));
  const nlohmann::json flags = nlohmann::json::parse(flags_in);
  EXPECT_EQ(flags["frames"], 378);
  EXPECT_EQ(flags["stages"].size(), 2u);

  r = runCli("check --robot armar3 " + file("k.armar3") + " --report " + file("report.json"));
  ASSERT_TRUE(r.exit_code == 0 || r.exit_code == 1) << r.err;
  std::ifstream report_in(file("report.json"));
  const nlohmann::json report = nlohmann::json::parse(report_in);
  EXPECT_EQ(report["frames"], 378);
  EXPECT_EQ(report["verdict"], r.exit_code == 0 ? "pass" : "fail");
}

TEST_F(CliConvertFormats, BvhToMmmToBvhToMmmRoundTrips) {
  CliResult r = runCli("convert --from bvh --to mmm " + kBvh + " " + file("a.mmm"));
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.err.find("mapping 'cmu'"), std::string::npos) << r.err;
  ASSERT_EQ(runCli("convert --from mmm --to bvh " + file("a.mmm") + " " + file("b.bvh")).exit_code, 0);
  ASSERT_EQ(runCli("convert --from bvh --to mmm " + file("b.bvh") + " " + file("c.mmm")).exit_code, 0);
  const Motion a = readMotionText(file("a.mmm"), mmmLayout());
  const Motion c = readMotionText(file("c.mmm"), mmmLayout());
  ASSERT_EQ(a.frameCount(), 994);
  ASSERT_EQ(c.frameCount(), 994);
  // Angles (every column but the root translation, which the BVH writes in cm) within 1e-9 rad.
  EXPECT_LT((a.frames.rightCols(49) - c.frames.rightCols(49)).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((a.frames.leftCols(3) - c.frames.leftCols(3)).cwiseAbs().maxCoeff(), 1e-6);  // mm
}

TEST_F(CliConvertFormats, BadInputsExitTwoAndWriteNothing) {
  write(file("bad.xml"), "<MMM><Motion name=\"x\"><JointOrder><Joint name=\"LSx_joint\"/></JointOrder>");
  CliResult r = runCli("convert --from kit --to mmm " + file("bad.xml") + " " + file("out.mmm"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.xml"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("out.mmm")));

  write(file("bad.bvh"), "HIERARCHY\nROOT Hips\n{\n  OFFSET 0 0 0\n  CHANNELS 7 Xposition\n}\n");
  r = runCli("convert --from bvh --to mmm " + file("bad.bvh") + " " + file("out.mmm"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.bvh:"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("out.mmm")));

  r = runCli("convert --from kit --to mmm --bvh-unit cm " + kKit + " " + file("out.mmm"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_FALSE(fs::exists(file("out.mmm")));
}

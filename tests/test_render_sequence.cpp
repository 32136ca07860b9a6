// `mmmsim render` end to end: the files of a sequence, byte-identical re-renders for one seed,
// noise that changes with the seed, and input errors (exit 2, nothing overwritten).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/imgcodecs.hpp>
#include <sstream>
#include <unistd.h>

#include "cli_runner.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/render/stereo_calibration.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;

namespace {

const fs::path kWave = fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo/wave_2m.json";

fs::path freshDir(const std::string& name) {
  // The pid keeps parallel ctest processes (one per test) apart.
  const fs::path dir = fs::temp_directory_path() / ("mmmsim_test_render_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

/// Relative path → contents of every file below dir.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = slurp(e.path());
  return files;
}

/// Renders three frames of the wave scenario once per seed (shared by the tests).
const fs::path& rendered(int seed, const std::string& tag) {
  static std::map<std::string, fs::path> done;
  const std::string key = std::to_string(seed) + tag;
  if (!done.count(key)) {
    const fs::path dir = freshDir(key);
    const auto r = runCli("render " + kWave.string() + " --out " + dir.string() + " --frames 3 --seed " +
                          std::to_string(seed) + " --depth --segmentation --quiet");
    EXPECT_EQ(r.exit_code, 0) << r.err;
    done[key] = dir;
  }
  return done[key];
}

}  // namespace

TEST(RenderSequence, WritesEveryFile) {
  const fs::path& dir = rendered(7, "a");
  for (const char* f : {"calibration.yml", "sequence.json", "scene.xml", "groundtruth/mmm.txt", "groundtruth/hmc.txt",
                        "groundtruth/points.csv", "left/000000.png", "left/000002.png", "right/000002.png",
                        "depth/left_000001.png", "depth/right_000002.png", "segmentation/left_000000.png",
                        "segmentation/right_000002.png"})
    EXPECT_TRUE(fs::is_regular_file(dir / f)) << f;
  EXPECT_FALSE(fs::exists(dir / "left/000003.png"));

  const cv::Mat left = cv::imread((dir / "left/000001.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(left.cols, 640);
  EXPECT_EQ(left.rows, 480);
  EXPECT_EQ(left.type(), CV_8UC3);
  const cv::Mat depth = cv::imread((dir / "depth/left_000001.png").string(), cv::IMREAD_UNCHANGED);
  ASSERT_EQ(depth.type(), CV_16UC1);
  // The subject stands 2.3 m in front of the robot: depths of a few metres, in millimetres.
  double lo, hi;
  cv::minMaxLoc(depth, &lo, &hi, nullptr, nullptr, depth > 0);
  EXPECT_GT(lo, 500);
  EXPECT_LT(hi, 20000);
  const cv::Mat seg = cv::imread((dir / "segmentation/left_000001.png").string(), cv::IMREAD_UNCHANGED);
  EXPECT_EQ(seg.type(), CV_16UC1);

  const mmmsim::Motion mmm = mmmsim::readMotionText(dir / "groundtruth/mmm.txt", mmmsim::mmmLayout());
  EXPECT_EQ(mmm.frameCount(), 3);
  EXPECT_NEAR(mmm.frames(0, 1), 2300, 1e-9);  // root y placed 2.3 m in front of the robot
  const mmmsim::Motion hmc = mmmsim::readMotionText(dir / "groundtruth/hmc.txt", mmmsim::hmcLayout());
  EXPECT_EQ(hmc.frameCount(), 3);

  std::istringstream csv(slurp(dir / "groundtruth/points.csv"));
  std::string line;
  int rows = 0;
  std::getline(csv, line);
  EXPECT_EQ(line.rfind("frame,time_ms,point,x_world_mm", 0), 0u);
  while (std::getline(csv, line)) ++rows;
  EXPECT_EQ(rows, 3 * 9);

  const mmmsim::render::StereoCalibration c = mmmsim::render::readCalibrationYaml(dir / "calibration.yml");
  EXPECT_NEAR(c.baselineM(), 0.093, 1e-9);  // ARMAR-III's eyes, 93 mm apart
  EXPECT_NEAR(c.left.K(0, 0), 240.0 / std::tan(48.5 * M_PI / 360.0), 1e-9);
}

TEST(RenderSequence, SameSeedGivesByteIdenticalFiles) {
  const auto a = tree(rendered(7, "a"));
  const auto b = tree(rendered(7, "b"));
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 20u);
  for (const auto& [name, contents] : a) {
    ASSERT_TRUE(b.count(name)) << name;
    EXPECT_TRUE(contents == b.at(name)) << name << " differs between two renders with the same seed";
  }
}

TEST(RenderSequence, SeedChangesOnlyTheNoise) {
  const fs::path& a = rendered(7, "a");
  const fs::path& c = rendered(8, "c");
  EXPECT_EQ(slurp(a / "groundtruth/points.csv"), slurp(c / "groundtruth/points.csv"));
  EXPECT_EQ(slurp(a / "depth/left_000000.png"), slurp(c / "depth/left_000000.png"));
  const cv::Mat ia = cv::imread((a / "left/000000.png").string()), ic = cv::imread((c / "left/000000.png").string());
  cv::Mat diff;
  cv::absdiff(ia, ic, diff);
  // Two independent N(0, 2²) draws differ by |N(0, 8)|: mean ≈ 2.26 grey levels.
  const double mean = cv::mean(diff)[0];
  EXPECT_GT(mean, 1.5);
  EXPECT_LT(mean, 3.0);
}

TEST(RenderSequence, BadInputIsExitTwoAndNamesTheFile) {
  const fs::path dir = freshDir("bad");
  fs::create_directories(dir);
  const fs::path bad = dir / "broken.json";
  std::ofstream(bad) << "{\n  \"name\": \"x\",\n  \"subject\": {\"height_m\": 1.7,}\n}\n";
  auto r = runCli("render " + bad.string() + " --out " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("broken.json"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("line 3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "out" / "calibration.yml"));

  const fs::path typo = dir / "typo.json";
  std::ofstream(typo) << R"({"subject": {"hieght_m": 1.7}, "motion": {"keyframes": [{"t_ms": 0}]}})";
  r = runCli("render " + typo.string() + " --out " + (dir / "out").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("subject.hieght_m: unknown key"), std::string::npos) << r.err;

  // The output would overwrite the scenario itself.
  const fs::path as_sequence = dir / "sequence.json";
  fs::copy_file(kWave, as_sequence);
  const std::string before = slurp(as_sequence);
  r = runCli("render " + as_sequence.string() + " --out " + dir.string() + " --frames 1 --quiet");
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(slurp(as_sequence), before);
}

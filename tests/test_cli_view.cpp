// mmmsim view --video (headless recording of the MMM | ARMAR-III side-by-side replay) and
// mmmsim render-model (zero-pose pictures), end to end through the CLI.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "cli_runner.hpp"

using mmmsim::test::CliResult;
using mmmsim::test::runCli;
namespace fs = std::filesystem;

namespace {

class CliView : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("mmmsim_view_" + std::to_string(::getpid()) + "_" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::string file(const std::string& name) const { return (dir_ / name).string(); }
  fs::path dir_;
};

/// Standard deviation of the grey image: 0 for a blank picture.
double contrast(const cv::Mat& bgr) {
  cv::Mat grey;
  bgr.convertTo(grey, CV_64F);
  cv::Scalar mean, stddev;
  cv::meanStdDev(grey.reshape(1), mean, stddev);
  return stddev[0];
}

}  // namespace

TEST_F(CliView, VideoRecordsEveryFrameHeadless) {
  // The wave scenario's MMM motion, 1 s of it at 100 Hz (video at 25 fps: 26 frames).
  ASSERT_EQ(runCli("scenario motion " + std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/wave.json --out " + file("wave.txt")).exit_code, 0);
  {
    std::ifstream in(file("wave.txt"));
    std::ofstream out(file("short.txt"));
    std::string line;
    for (int i = 0; i < 101 && std::getline(in, line); ++i) out << line << "\n";
  }
  const CliResult r = runCli("view " + file("short.txt") + " --robot armar3 --video " + file("v.avi") +
                             " --fps 25 --width 320 --pixels-high 240");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  cv::VideoCapture video(file("v.avi"));
  ASSERT_TRUE(video.isOpened());
  int frames = 0;
  cv::Mat image, first;
  while (video.read(image)) {
    if (frames == 0) first = image.clone();
    ++frames;
  }
  EXPECT_EQ(frames, 26);
  ASSERT_FALSE(first.empty());
  EXPECT_EQ(first.cols, 320);
  EXPECT_EQ(first.rows, 240);
  EXPECT_GT(contrast(first), 5.0) << "a blank video";
}

// --robot g1 --robot-mjcf: the same replay with the generic retargeting onto the user's G1 model,
// drawn turned into the MMM's world; the picture differs from ARMAR-III's (another robot is drawn
// at the same place, with the same camera).
TEST_F(CliView, RobotByDefinitionIsDrawnBesideTheMmm) {
  const std::string wave = std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/wave.json";
  const std::string g1 = std::string(MMMSIM_SHARED_DIR) + "/data/robots/unitree_g1/scene.xml";
  const std::string size = " --fps 5 --width 320 --pixels-high 240";
  ASSERT_EQ(runCli("view " + wave + " --robot g1 --robot-mjcf " + g1 + " --video " + file("g1.avi") + size).exit_code, 0);
  ASSERT_EQ(runCli("view " + wave + " --robot armar3 --video " + file("armar.avi") + size).exit_code, 0);
  cv::VideoCapture a(file("g1.avi")), b(file("armar.avi"));
  cv::Mat fa, fb;
  ASSERT_TRUE(a.read(fa) && b.read(fb));
  EXPECT_GT(contrast(fa), 5.0) << "a blank video";
  cv::Mat diff;
  cv::absdiff(fa, fb, diff);
  EXPECT_GT(cv::mean(diff)[0], 0.5) << "the G1 view looks like the ARMAR-III one";
  EXPECT_EQ(runCli("view " + wave + " --robot g1 --video " + file("x.avi")).exit_code, 2) << "g1 needs --robot-mjcf";
  EXPECT_FALSE(fs::exists(file("x.avi")));
}

// adapt's HTML report on a robot by definition shows the human and the robot at the frame with the
// largest segment error (rendered like `view`, so it lives with the display tests).
TEST_F(CliView, AdaptReportOnG1ShowsTheHumanAndTheRobot) {
  const std::string g1 = std::string(MMMSIM_SHARED_DIR) + "/data/robots/unitree_g1/scene.xml";
  const CliResult r = runCli("adapt --robot g1 --robot-mjcf " + g1 + " " + std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/wave.json --out " +
                             file("t.txt") + " --html " + file("r.html"));
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  std::ifstream in(file("r.html"));
  const std::string page((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(page.find("<h2>The human and the robot</h2>"), std::string::npos);
  EXPECT_NE(page.find("data:image/png;base64,"), std::string::npos) << "no picture in the report";
  EXPECT_NE(page.find("largest segment error against the MMM"), std::string::npos);
}

TEST_F(CliView, BadInputExitsTwoAndWritesNothing) {
  { std::ofstream(file("bad.txt")) << "1 2 3\n"; }
  const CliResult r = runCli("view " + file("bad.txt") + " --video " + file("v.avi"));
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.txt"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(file("v.avi")));
}

TEST_F(CliView, RenderModelWritesAPictureOfEachModel) {
  for (const std::string model : {"mmm", "armar3", "hmc"}) {
    const CliResult r = runCli("render-model " + model + " --out " + file(model + ".png") + " --width 160 --pixels-high 200");
    ASSERT_EQ(r.exit_code, 0) << r.err;
    const cv::Mat image = cv::imread(file(model + ".png"));
    ASSERT_FALSE(image.empty()) << model;
    EXPECT_EQ(image.cols, 160);
    EXPECT_EQ(image.rows, 200);
    EXPECT_GT(contrast(image), 5.0) << model;
  }
  EXPECT_EQ(runCli("render-model robotx --out " + file("x.png")).exit_code, 2);
  EXPECT_FALSE(fs::exists(file("x.png")));
  // A robot given by a definition, from the user's MJCF.
  const std::string g1 = std::string(MMMSIM_SHARED_DIR) + "/data/robots/unitree_g1/scene.xml";
  const CliResult r = runCli("render-model g1 --robot-mjcf " + g1 + " --out " + file("g1.png") + " --width 160 --pixels-high 200");
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const cv::Mat image = cv::imread(file("g1.png"));
  ASSERT_FALSE(image.empty());
  EXPECT_EQ(image.cols, 160);
  EXPECT_GT(contrast(image), 5.0);
  EXPECT_EQ(runCli("render-model g1 --out " + file("y.png")).exit_code, 2) << "g1 needs its MJCF";
  EXPECT_FALSE(fs::exists(file("y.png")));
}

// Captured motion in stereo scenes: time windows, speed, recentring onto the subject and height
// scaling (motion_clip.hpp), and a scenario whose motion is a real KIT capture read through
// converters/motion_io — the way `mmmsim render` reads it.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>

#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/render/keyframe_motion.hpp"
#include "mmmsim/render/motion_clip.hpp"
#include "mmmsim/render/stereo_scenario.hpp"

namespace mmmsim::render {
namespace {
namespace fs = std::filesystem;

const fs::path kKitFile = fs::path(MMMSIM_SHARED_DIR) / "data/external/mmm/kitml_00001_mmm.xml";
const fs::path kBvhFile = fs::path(MMMSIM_SHARED_DIR) / "data/external/bvh/cmu_131_01.bvh";

/// A random MMM motion at 100 Hz: every angle random, the root walking a random path.
Motion randomMotion(std::mt19937& rng, int frames) {
  std::uniform_real_distribution<double> angle(-1.2, 1.2), step(-20, 20);
  Motion m(mmmLayout(), frames);
  const int t = m.layout->at("tRT").offset;
  for (int i = 0; i < frames; ++i) {
    m.timestamps_ms[static_cast<size_t>(i)] = 10.0 * i + 250;
    for (int c = 0; c < m.dof(); ++c) m.frames(i, c) = angle(rng);
    for (int c = 0; c < 3; ++c) m.frames(i, t + c) = i ? m.frames(i - 1, t + c) + step(rng) : 1000 * angle(rng) + (c == 2 ? 2000 : 0);
  }
  return m;
}

Eigen::Matrix3d rootRotation(const Motion& m, int frame) {
  const int r = m.layout->at("RT").offset;
  return composeEuler(kXZY, Eigen::Vector3d(m.frames(frame, r), m.frames(frame, r + 1), m.frames(frame, r + 2)));
}
Eigen::Vector3d rootPosition(const Motion& m, int frame) {
  const int t = m.layout->at("tRT").offset;
  return {m.frames(frame, t), m.frames(frame, t + 1), m.frames(frame, t + 2)};
}

TEST(MotionClip, WindowAndSpeedSelectFramesAndRescaleTime) {
  std::mt19937 rng(7);
  const Motion m = randomMotion(rng, 300);  // 0 … 2.99 s after its first timestamp
  for (double speed : {0.5, 1.0, 2.5}) {
    const Motion c = clipMotion(m, 500, 1200, speed);
    ASSERT_EQ(c.frameCount(), 71);  // 0.50 … 1.20 s at 100 Hz
    EXPECT_DOUBLE_EQ(c.timestamps_ms.front(), 0.0);
    EXPECT_NEAR(c.timestamps_ms.back(), 700.0 / speed, 1e-9);
    EXPECT_EQ(c.frames.row(0), m.frames.row(50));  // frames are copied, not interpolated
    EXPECT_EQ(c.frames.row(70), m.frames.row(120));
  }
  EXPECT_EQ(clipMotion(m, 0, -1, 1).frameCount(), 300);  // end < 0: to the end
  EXPECT_THROW(clipMotion(m, 5000, -1, 1), std::invalid_argument);
  EXPECT_THROW(clipMotion(m, 0, -1, 0), std::invalid_argument);
}

TEST(MotionClip, RecentringStartsAtTheOriginFacingForwardAndKeepsTheMotionRelative) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const Motion m = randomMotion(rng, 40);
    const double scale = std::uniform_real_distribution<double>(0.8, 1.2)(rng);
    const Motion r = recentreMmmMotion(m, scale);
    // Mean horizontal root position at the origin, root height scaled, first frame facing +y.
    EXPECT_NEAR(r.frames.col(m.layout->at("tRT").offset).mean(), 0, 1e-9);
    EXPECT_NEAR(r.frames.col(m.layout->at("tRT").offset + 1).mean(), 0, 1e-9);
    EXPECT_NEAR(rootPosition(r, 0).z(), scale * rootPosition(m, 0).z(), 1e-9);
    EXPECT_NEAR(meanRootHeadingRad(r), 0, 1e-9);
    // One rigid motion about z for every frame (scaled): relative root poses are unchanged.
    const double yaw = meanRootHeadingRad(m);
    for (int f = 1; f < m.frameCount(); ++f) {
      EXPECT_LT(rotationDistance(rootRotation(r, f), Rz(-yaw) * rootRotation(m, f)), 1e-9);
      const Eigen::Vector3d d_in = rootPosition(m, f) - rootPosition(m, 0), d_out = rootPosition(r, f) - rootPosition(r, 0);
      EXPECT_LT((d_out - scale * (Rz(-yaw) * d_in)).norm(), 1e-6);
    }
    // Joint angles other than the root are untouched.
    for (const char* joint : {"RS", "LE", "RK", "LA"}) {
      const int o = m.layout->at(joint).offset;
      EXPECT_EQ(r.frames.col(o), m.frames.col(o));
    }
  }
}

MotionFileContent readAny(const fs::path& path) {
  converters::MotionRead read = converters::readMotionAnyDetailed(path, converters::MotionFormat::Auto);
  return {std::move(read.motion), read.height_m};
}

std::string scenarioWith(const std::string& motion_json, double height_m) {
  return R"({"rate_hz": 30, "subject": {"height_m": )" + std::to_string(height_m) +
         R"(, "x_m": 0.2, "y_m": 2.5, "yaw_deg": 180}, "motion": )" + motion_json + "}";
}

TEST(MotionClip, ScenarioPlaysAWindowOfARealKitCaptureInFrontOfTheRobot) {
  const MotionFileContent kit = readAny(kKitFile);
  ASSERT_TRUE(kit.height_m.has_value());
  const std::string motion = R"({"file": ")" + kKitFile.string() + R"(", "start_s": 1.0, "end_s": 3.0, "speed": 2})";
  const StereoScenario s = parseStereoScenario(scenarioWith(motion, 1.60), "clip.json", fs::temp_directory_path(), readAny);
  // 2 s of capture at twice the speed: 1 s, 31 frames at 30 Hz.
  EXPECT_NEAR(s.motion.durationMs(), 1000.0, 12.0);
  EXPECT_EQ(s.frames, 31);
  const Motion world = worldMotion(s);
  ASSERT_EQ(world.frameCount(), 31);
  // The clip's path is centred where the subject is placed (its 30 Hz samples within a few mm of
  // the 100 Hz mean), it faces the robot (−y) on average, the root height is scaled from the
  // captured person to 1.60 m.
  const int wt = world.layout->at("tRT").offset;
  EXPECT_NEAR(world.frames.col(wt).mean(), 200, 15);
  EXPECT_NEAR(world.frames.col(wt + 1).mean(), 2500, 15);
  EXPECT_NEAR(std::remainder(meanRootHeadingRad(world) - M_PI, 2 * M_PI), 0, 0.02);
  const Motion window = clipMotion(kit.mmm, 1000, 3000, 2);
  EXPECT_NEAR(rootPosition(world, 0).z(), rootPosition(window, 0).z() * 1.60 / *kit.height_m, 1e-6);
  // Joint angles are the capture's (sampled at 30 Hz from 100 Hz: frame 0 is the window's first).
  EXPECT_EQ(world.frames(0, world.layout->at("RS").offset), window.frames(0, window.layout->at("RS").offset));
}

TEST(MotionClip, ScenarioReadsABvhCaptureAndKeepsItAsIsWhenAsked) {
  const std::string motion = R"({"file": ")" + kBvhFile.string() + R"(", "end_s": 2.0, "placement": "as_is"})";
  const StereoScenario s = parseStereoScenario(scenarioWith(motion, 1.75), "clip.json", fs::temp_directory_path(), readAny);
  const Motion capture = clipMotion(readAny(kBvhFile).mmm, 0, 2000, 1);
  EXPECT_EQ(s.motion.frames, capture.frames);
}

TEST(MotionClip, BadWindowsAndFormatsAreErrorsNamingTheScenario) {
  auto errorOf = [](const std::string& motion, const MotionFileReader& reader) {
    try {
      parseStereoScenario(scenarioWith(motion, 1.75), "clip.json", fs::temp_directory_path(), reader);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const std::string file = R"("file": ")" + kKitFile.string() + R"(")";
  EXPECT_NE(errorOf("{" + file + R"(, "start_s": 500})", readAny).find("holds no frame"), std::string::npos);
  EXPECT_NE(errorOf("{" + file + R"(, "start_s": 2, "end_s": 1})", readAny).find("end_s must be greater than start_s"), std::string::npos);
  EXPECT_NE(errorOf("{" + file + R"(, "speed": 0})", readAny).find("motion.speed"), std::string::npos);
  EXPECT_NE(errorOf("{" + file + R"(, "placement": "centre"})", readAny).find("'centre' is not one of"), std::string::npos);
  // The default reader knows only the seed's text format: a KIT file is a clear error naming it.
  EXPECT_NE(errorOf("{" + file + "}", readMmmTextMotion).find("kitml_00001_mmm.xml"), std::string::npos);
}

}  // namespace
}  // namespace mmmsim::render

// Stereo scenario files: parsing, validation messages, keyframe motions and placement in the
// world (no OpenGL needed).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/render/keyframe_motion.hpp"
#include "mmmsim/render/stereo_scenario.hpp"

using namespace mmmsim;
using namespace mmmsim::render;
namespace fs = std::filesystem;

namespace {

StereoScenario parse(const std::string& text) { return parseStereoScenario(text, "test.json", fs::temp_directory_path()); }

std::string errorOf(const std::string& text) {
  try {
    parse(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(RenderScenario, ShippedScenariosLoad) {
  int count = 0;
  for (const auto& e : fs::directory_iterator(fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo")) {
    if (e.path().extension() != ".json") continue;
    const StereoScenario s = loadStereoScenario(e.path());
    EXPECT_EQ(s.name, e.path().stem().string());
    EXPECT_GT(s.frames, 30);
    const double distance = std::hypot(s.subject.x_m - s.cameras.robot_x_m, s.subject.y_m - s.cameras.robot_y_m);
    EXPECT_GE(distance, 1.5) << s.name;  // SPEC §7: 1.5–3 m in front of the robot
    EXPECT_LE(distance, 3.0) << s.name;
    ++count;
  }
  EXPECT_GE(count, 3);
}

TEST(RenderScenario, DefaultsAndValues) {
  const StereoScenario s = parse(R"({"name": "t", "rate_hz": 25,
      "subject": {"height_m": 1.8, "y_m": 2.5, "sleeves": "short", "shirt_texture": "speckle"},
      "cameras": {"rig": "free", "baseline_mm": 120, "position_m": [0, 0, 1.5], "look_at_m": [0, 2, 1]},
      "scene": {"noise_sigma": 4},
      "motion": {"keyframes": [{"t_ms": 0}, {"t_ms": 1000, "joints": {"RS": [1, 0, -0.5], "REx_joint": 0.7}}]}})");
  EXPECT_EQ(s.subject.height_m, 1.8);
  EXPECT_TRUE(s.subject.appearance.short_sleeves);
  EXPECT_EQ(s.subject.appearance.shirt_texture, "speckle");
  EXPECT_EQ(s.cameras.rig, CameraSetup::Rig::Free);
  EXPECT_DOUBLE_EQ(s.cameras.baseline_m, 0.12);
  EXPECT_EQ(s.scene.noise_sigma, 4);
  EXPECT_EQ(s.cameras.width, 640);
  ASSERT_EQ(s.motion.frameCount(), 26);  // 0 … 1000 ms at 25 Hz
  const JointLayout& L = *s.motion.layout;
  // The root stands at hip height 0.53 H; joints not named are 0.
  EXPECT_DOUBLE_EQ(s.motion.frames(0, L.at("tRT").offset + 2), 530.0 * 1.8);
  EXPECT_DOUBLE_EQ(s.motion.frames(25, L.at("RS").offset), 1.0);
  EXPECT_DOUBLE_EQ(s.motion.frames(25, L.at("RS").offset + 2), -0.5);
  EXPECT_DOUBLE_EQ(s.motion.frames(25, L.componentIndex("REx_joint")), 0.7);
  EXPECT_DOUBLE_EQ(s.motion.frames(25, L.at("LS").offset), 0.0);
  // Minimum jerk: half-way in time is half-way in value.
  EXPECT_NEAR(s.motion.frames(12, L.at("RS").offset) + s.motion.frames(13, L.at("RS").offset), 1.0, 1e-12);
}

TEST(RenderScenario, ErrorsNameTheFileAndPlace) {
  EXPECT_NE(errorOf("{\n \"name\": 3,\n}").find("test.json"), std::string::npos);
  EXPECT_NE(errorOf("{\n \"a\": 1,\n}").find("line 3"), std::string::npos);
  EXPECT_NE(errorOf(R"({"motion": {"keyframes": [{"t_ms": 0}]}, "colour": 1})").find("colour: unknown key"), std::string::npos);
  EXPECT_NE(errorOf(R"({"subject": {"height_m": 7}, "motion": {"keyframes": [{"t_ms": 0}]}})").find("subject.height_m: value 7 outside"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"subject": {"skin_rgb": [1, 2, 0]}, "motion": {"keyframes": [{"t_ms": 0}]}})").find("subject.skin_rgb"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"motion": {"keyframes": [{"t_ms": 0, "joints": {"XX": [1]}}]}})").find("unknown MMM joint 'XX'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"motion": {"keyframes": [{"t_ms": 0, "joints": {"RS": [1, 2]}}]}})").find("motion.keyframes[0].joints.RS"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"motion": {"keyframes": [{"t_ms": 10}, {"t_ms": 10}]}})").find("keyframes[1].t_ms"), std::string::npos);
  EXPECT_NE(errorOf(R"({"subject": {}})").find("missing 'motion'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"motion": {"file": "no_such_motion.txt"}})").find("no_such_motion.txt"), std::string::npos);
  EXPECT_NE(errorOf(R"({"cameras": {"rig": "kinect"}, "motion": {"keyframes": [{"t_ms": 0}]}})").find("'kinect' is not one of"),
            std::string::npos);
}

TEST(RenderScenario, PlacementMovesAndTurnsTheRoot) {
  const LayoutPtr& layout = mmmLayout();
  Motion m(layout, 2);
  m.timestamps_ms = {0, 100};
  const int t = layout->at("tRT").offset, r = layout->at("RT").offset;
  m.frames(0, t + 0) = 100;  // 10 cm to the subject's right
  m.frames(0, t + 2) = 900;
  m.frames(1, r + 1) = 0.3;  // turned 0.3 rad to the left (about +z)
  const Motion w = placeMmmMotion(m, 0.5, 2.0, M_PI);  // facing −y, 2 m ahead
  EXPECT_NEAR(w.frames(0, t + 0), 500 - 100, 1e-9);  // the subject's right is world −x now
  EXPECT_NEAR(w.frames(0, t + 1), 2000, 1e-9);
  EXPECT_NEAR(w.frames(0, t + 2), 900, 1e-9);
  for (int f = 0; f < 2; ++f) {
    const Eigen::Vector3d in(m.frames(f, r), m.frames(f, r + 1), m.frames(f, r + 2));
    const Eigen::Vector3d out(w.frames(f, r), w.frames(f, r + 1), w.frames(f, r + 2));
    EXPECT_LT(rotationDistance(composeEuler(kXZY, out), Rz(M_PI) * composeEuler(kXZY, in)), 1e-12);
  }
  // Continuous: yaw π + 0.3 stays near the previous frame's π (not wrapped to −π + 0.3).
  EXPECT_NEAR(w.frames(1, r + 1) - w.frames(0, r + 1), 0.3, 1e-12);
}

TEST(RenderScenario, ResampleHoldsTheLastFrame) {
  Motion m(mmmLayout(), 2);
  m.timestamps_ms = {0, 100};
  m.frames(1, 10) = 1.0;
  const Motion r = resampleLinear(m, 20, 4);  // 0, 50, 100, 150 ms
  ASSERT_EQ(r.frameCount(), 4);
  EXPECT_DOUBLE_EQ(r.frames(1, 10), 0.5);
  EXPECT_DOUBLE_EQ(r.frames(3, 10), 1.0);
  EXPECT_DOUBLE_EQ(r.timestamps_ms[3], 150);
}

// Hand identity through an arm crossing, end to end: a subject in long sleeves crosses both
// forearms in front of the chest (the two hand blobs pass through each other and merge in the
// images) and opens them again, rendered offscreen and tracked from the first-frame search. The
// tracker's left hand must stay the subject's left hand: in every frame in which the true hands are
// apart, the estimated left hand is nearer the true left hand than the true right one (and the same
// for the right). The run is also tracked with one thread instead of two (identical output).
#include <gtest/gtest.h>

#include <filesystem>
#include <unistd.h>

#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/render/sequence_renderer.hpp"
#include "mmmsim/render/stereo_scenario.hpp"
#include "mmmsim/tracker/evaluation.hpp"

namespace fs = std::filesystem;
using namespace mmmsim;

namespace {

// Crossed at 0.9–1.3 s (each hand ahead of the other forearm's elbow), open again by 2.0 s.
constexpr const char* kScenario = R"({
  "name": "test_cross_forearms_1p75m",
  "description": "Test scene: a 1.75 m person in a blue long-sleeved shirt 2.3 m in front of ARMAR-III crosses both forearms in front of the chest and opens them.",
  "rate_hz": 30,
  "subject": {
    "height_m": 1.75, "mass_kg": 70, "x_m": 0.0, "y_m": 2.3, "yaw_deg": 180,
    "skin_rgb": [0.85, 0.66, 0.55], "shirt_rgb": [0.15, 0.25, 0.55], "trousers_rgb": [0.25, 0.25, 0.25],
    "shoes_rgb": [0.2, 0.2, 0.2], "sleeves": "long"
  },
  "cameras": {"rig": "armar3", "fovy_deg": 48.5, "width": 640, "height": 480, "robot_joints": {"Cameras": 0.26}},
  "scene": {"background_rgb": [0.60, 0.62, 0.66], "ambient": 0.3, "diffuse": 0.6, "light_direction": [0.0, 0.6, -1.0], "noise_sigma": 2.0},
  "motion": {
    "keyframes": [
      {"t_ms": 0},
      {"t_ms": 900, "joints": {"LS": [0.4, 0.0, -1.0], "LE": [1.3, 0.0], "RS": [0.3, 0.0, 1.0], "RE": [1.7, 0.0]}},
      {"t_ms": 1300, "joints": {"LS": [0.4, 0.0, -1.0], "LE": [1.3, 0.0], "RS": [0.3, 0.0, 1.0], "RE": [1.7, 0.0]}},
      {"t_ms": 2000, "joints": {"LS": [0.6, 0.0, 0.5], "LE": [0.6, 0.0], "RS": [0.6, 0.0, -0.5], "RE": [0.6, 0.0]}}
    ]
  }
})";
constexpr int kFrames = 60;

const fs::path& sequenceDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("mmmsim_test_tracker_crossing_" + std::to_string(getpid()));
    fs::remove_all(d);
    const render::StereoScenario scenario = render::parseStereoScenario(kScenario, "test_tracker_crossing", fs::path(MMMSIM_SOURCE_DIR));
    render::SequenceOptions o;
    o.out_dir = d;
    o.frames = kFrames;
    o.seed = 5;
    o.progress = ProgressBar::Mode::Never;
    o.to_hmc = [](const Motion& mmm_world) { return converters::mmmToHmc(mmm_world, converters::HmcRanges{}); };
    render::renderSequence(scenario, o);
    return d;
  }();
  return dir;
}

tracker::TrackRun track(int threads) {
  const tracker::StereoSequence seq = tracker::openStereoSequence(sequenceDir());
  tracker::RunOptions o;
  o.tracker.threads = threads;
  o.tracker.seed = 1;
  return tracker::trackSequence(seq, o);
}

}  // namespace

TEST(TrackerCrossing, KeepsHandIdentityThroughAnArmCrossing) {
  const tracker::StereoSequence seq = tracker::openStereoSequence(sequenceDir());
  ASSERT_EQ(seq.frameCount(), kFrames);
  ASSERT_TRUE(seq.truth.has_value());
  const tracker::TrackRun run = track(2);
  ASSERT_EQ(static_cast<int>(run.poses.size()), kFrames);
  const auto& truth = *seq.truth;
  constexpr int kLeft = static_cast<int>(tracker::TruthPoint::LeftHand), kRight = static_cast<int>(tracker::TruthPoint::RightHand);
  // The scene does cross: the true left hand passes to the subject's right of the right hand.
  double most_crossed_m = 0;
  for (const tracker::TruthFrame& t : truth) most_crossed_m = std::max(most_crossed_m, (t[kLeft] - t[kRight]).x());
  ASSERT_GT(most_crossed_m, 0.08) << "the forearms do not cross";
  int checked = 0;
  for (int f = 0; f < kFrames; ++f) {
    const tracker::TruthFrame& t = truth[static_cast<size_t>(f)];
    if ((t[kLeft] - t[kRight]).norm() < 0.15) continue;  // too close to tell the hands apart
    ++checked;
    const tracker::HmcPose& p = run.poses[static_cast<size_t>(f)];
    const Eigen::Vector3d& left = p.p_world_hand_m[tracker::Side::Left];
    const Eigen::Vector3d& right = p.p_world_hand_m[tracker::Side::Right];
    EXPECT_LT((left - t[kLeft]).norm(), (left - t[kRight]).norm()) << "frame " << f << ": the left hand is on the right one";
    EXPECT_LT((right - t[kRight]).norm(), (right - t[kLeft]).norm()) << "frame " << f << ": the right hand is on the left one";
  }
  EXPECT_GT(checked, kFrames / 2);
  // And it tracks the crossing, not just stays on the right side.
  const tracker::Evaluation ev = tracker::evaluateRun(run.poses, truth);
  EXPECT_LT(ev.group("hands").mean_mm, 60.0);
  EXPECT_LT(ev.group("head").mean_mm, 30.0);

  const tracker::TrackRun one_thread = track(1);
  EXPECT_TRUE(run.hmc.frames == one_thread.hmc.frames) << "1 thread instead of 2: not identical";

  fs::remove_all(sequenceDir());
}

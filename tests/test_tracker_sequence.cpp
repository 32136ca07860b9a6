// The tracker end to end on a rendered sequence: the first second of the wave scenario
// (scenarios/stereo/wave_2m.json, the right arm rising into the wave) rendered offscreen, tracked
// from the first-frame search, scored against the ground truth, and tracked a second time with the
// same seed (identical HMC output) and with another thread count (also identical: the random
// numbers are drawn per particle from a counter-based generator); then started from a wrong state,
// it finds itself lost and recovers.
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

constexpr int kFrames = 30;

/// Renders the frames once for all tests of this program.
const fs::path& sequenceDir() {
  static const fs::path dir = [] {
    const fs::path d = fs::temp_directory_path() / ("mmmsim_test_tracker_sequence_" + std::to_string(getpid()));
    fs::remove_all(d);
    const render::StereoScenario scenario =
        render::loadStereoScenario(fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo/wave_2m.json");
    render::SequenceOptions o;
    o.out_dir = d;
    o.frames = kFrames;
    o.seed = 3;
    o.progress = ProgressBar::Mode::Never;
    o.to_hmc = [](const Motion& mmm_world) { return converters::mmmToHmc(mmm_world, converters::HmcRanges{}); };
    render::renderSequence(scenario, o);
    return d;
  }();
  return dir;
}

tracker::TrackRun track(int threads, std::uint64_t seed) {
  const tracker::StereoSequence seq = tracker::openStereoSequence(sequenceDir());
  tracker::RunOptions o;
  o.tracker.threads = threads;
  o.tracker.seed = seed;
  return tracker::trackSequence(seq, o);
}

}  // namespace

// One test (one process: ctest runs every test in its own, and each would render again).
TEST(TrackerSequence, TracksTheWaveWithinBoundsDeterministically) {
  const tracker::StereoSequence seq = tracker::openStereoSequence(sequenceDir());
  ASSERT_EQ(seq.frameCount(), kFrames);
  ASSERT_TRUE(seq.truth.has_value());
  const tracker::TrackRun run = track(2, 1);
  ASSERT_EQ(static_cast<int>(run.poses.size()), kFrames);
  const tracker::Evaluation ev = tracker::evaluateRun(run.poses, *seq.truth);
  // Measured at the time of writing (600 particles × 3 layers): head ≈ 13, shoulders ≈ 7,
  // elbows ≈ 10, hands ≈ 10 mm. The bounds leave room for harmless changes but fail when the
  // tracker loses the arm or the height/sleeve decisions go wrong (≥ 60 mm then).
  EXPECT_LT(ev.group("head").mean_mm, 30.0);
  EXPECT_LT(ev.group("shoulders").mean_mm, 35.0);
  EXPECT_LT(ev.group("elbows").mean_mm, 45.0);
  EXPECT_LT(ev.group("hands").mean_mm, 40.0);
  EXPECT_LT(ev.group("hands").max_mm, 120.0);
  EXPECT_LE(ev.group("hands").share_over_100mm, 0.05);
  // The height is estimated from the first frame (the scenario's subject is 1.75 m).
  EXPECT_NEAR(run.geometry.height_m, 1.75, 0.05);
  EXPECT_EQ(run.hmc.frames.rows(), kFrames);
  EXPECT_TRUE(run.hmc.frames.allFinite());

  // Same seed: identical output, also with another thread count.
  const tracker::TrackRun again = track(2, 1);
  const tracker::TrackRun one_thread = track(1, 1);
  EXPECT_TRUE(run.hmc.frames == again.hmc.frames) << "same seed, same threads: not identical";
  EXPECT_TRUE(run.hmc.frames == one_thread.hmc.frames) << "same seed, 1 thread instead of 2: not identical";

  // Another seed draws other particles (the seed is used) and tracks as well.
  const tracker::TrackRun other = track(2, 2);
  EXPECT_FALSE(run.hmc.frames == other.hmc.frames);
  EXPECT_LT(tracker::evaluateRun(other.poses, *seq.truth).group("hands").mean_mm, 40.0);

  // Loss recovery: started 0.6 m to the side of the subject (the model's head on no skin), the
  // tracker notices within RecoveryOptions::frames, searches again, and from then on keeps the
  // head within 100 mm; without recovery it stays lost.
  tracker::RunOptions corrupted;
  corrupted.init_from_ground_truth = true;
  corrupted.init_offset_m = Eigen::Vector3d(0.6, 0, 0);
  const tracker::TrackRun recovered = tracker::trackSequence(seq, corrupted);
  const tracker::Evaluation recovered_ev = tracker::evaluateRun(recovered.poses, *seq.truth);
  const std::vector<double>& head_mm = recovered_ev.group("head").per_frame_mm;
  EXPECT_GT(head_mm[0], 400.0) << "the start is not wrong";
  int first_recovery = -1;
  for (int f = 0; f < kFrames && first_recovery < 0; ++f)
    if (recovered.frames[static_cast<size_t>(f)].recovered) first_recovery = f;
  ASSERT_GE(first_recovery, 0) << "never recovered";
  EXPECT_LE(first_recovery, corrupted.tracker.recovery.frames + 1);
  EXPECT_GT(recovered.frames[static_cast<size_t>(first_recovery)].head_gap_m, corrupted.tracker.recovery.head_gap_m);
  for (int f = first_recovery; f < kFrames; ++f) EXPECT_LT(head_mm[static_cast<size_t>(f)], 100.0) << "frame " << f;
  corrupted.tracker.recovery.enabled = false;
  const tracker::TrackRun stays_lost = tracker::trackSequence(seq, corrupted);
  EXPECT_GT(tracker::evaluateRun(stays_lost.poses, *seq.truth).group("head").per_frame_mm.back(), 300.0);

  fs::remove_all(sequenceDir());
}

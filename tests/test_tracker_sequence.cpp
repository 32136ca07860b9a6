// The tracker end to end on a rendered sequence: the first second of the wave scenario
// (scenarios/stereo/wave_2m.json, the right arm rising into the wave) rendered offscreen, tracked
// from the first-frame search, scored against the ground truth, and tracked a second time with the
// same seed (identical HMC output) and with another thread count (also identical: the random
// numbers are drawn per particle from a counter-based generator).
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

  fs::remove_all(sequenceDir());
}

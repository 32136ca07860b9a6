#pragma once
// `mmmsim render`: renders a stereo scenario into a sequence directory
//   calibration.yml              the pair's calibration (stereo_calibration.hpp)
//   left/NNNNNN.png, right/…     8-bit colour images (BGR PNG), with the scenario's image noise
//   depth/left_NNNNNN.png, …     optional: 16-bit z-depth in mm (0 = no surface), left and right
//   segmentation/left_NNNNNN.png optional: 16-bit mjModel geom id + 1 (0 = background)
//   groundtruth/mmm.txt          the MMM motion in the world frame (seed text format)
//   groundtruth/hmc.txt          its projection to the tracker's HMC (SequenceOptions::to_hmc, if given)
//   groundtruth/points.csv       per frame and point: world and left-camera mm, pixels, visibility
//   scene.xml                    the compiled MJCF scene
//   sequence.json                what is where: frame count, rate, file patterns, geom → body map
// Every file is written atomically; the same scenario, frame count and seed give byte-identical
// files (image noise is the only random part).
#include <cstdint>
#include <filesystem>
#include <functional>

#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/core/progress_bar.hpp"
#include "mmmsim/render/stereo_scenario.hpp"

namespace mmmsim::render {

struct SequenceOptions {
  std::filesystem::path out_dir;
  int frames = 0;               ///< ≤ 0: the scenario's frame count
  std::uint64_t seed = 0;
  bool depth = false;
  bool segmentation = false;
  GlBackend backend = GlBackend::Auto;
  ProgressBar::Mode progress = ProgressBar::Mode::Auto;
  /// The world MMM motion (mm, rad) → the tracker's HMC, written as groundtruth/hmc.txt; none
  /// when empty. Given by the caller (the CLI passes converters' f1 projection, mmmToHmc), so
  /// the renderer does not depend on the converters.
  std::function<Motion(const Motion& mmm_world)> to_hmc;
};

struct SequenceSummary {
  int frames = 0;
  double seconds = 0;
  bool hmc_written = false;
};

/// Renders the sequence. Throws UsageError when the output would overwrite the scenario or its
/// motion file, std::runtime_error on GL or I/O failure.
SequenceSummary renderSequence(const StereoScenario& scenario, const SequenceOptions& options);

}  // namespace mmmsim::render

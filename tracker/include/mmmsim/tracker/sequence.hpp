#pragma once
// A stereo sequence directory as `mmmsim render` writes it (sim/render/sequence_renderer.hpp):
// calibration.yml, left/NNNNNN.png, right/NNNNNN.png, sequence.json and, optionally, ground truth
// (groundtruth/points.csv, groundtruth/hmc.txt). Without sequence.json the images are the sorted
// *.png files of left/ and right/ and the rate is 30 Hz.
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

/// The ground-truth points of SPEC §7, in the renderer's order.
enum class TruthPoint : int { Head, LeftShoulder, RightShoulder, LeftElbow, RightElbow, LeftWrist, RightWrist, LeftHand, RightHand };
inline constexpr int kTruthPointCount = 9;
/// "head", "left_shoulder", …, "right_hand" (the names in points.csv).
const char* truthPointName(int point);

/// Per frame, the world positions (m) of the ground-truth points.
using TruthFrame = std::array<Eigen::Vector3d, kTruthPointCount>;

struct StereoSequence {
  std::filesystem::path dir;
  StereoRig rig;
  double rate_hz = 30;
  std::vector<std::filesystem::path> left, right;  ///< one image per frame
  std::vector<double> timestamps_ms;
  std::optional<std::vector<TruthFrame>> truth;   ///< from groundtruth/points.csv
  std::optional<Motion> truth_hmc;                ///< from groundtruth/hmc.txt
  std::optional<double> subject_height_m;         ///< sequence.json (ground truth: only for --init-from-gt)

  int frameCount() const { return static_cast<int>(left.size()); }
};

/// Opens a sequence directory (no image is read yet). Throws InputError naming the file and
/// place on a missing calibration, mismatched image counts, a malformed points.csv, ….
StereoSequence openStereoSequence(const std::filesystem::path& dir);
/// One image of a sequence as 8-bit BGR; throws InputError naming the file when it cannot be read.
cv::Mat readSequenceImage(const std::filesystem::path& path);

/// Parses points.csv text; `frames` is the expected frame count (rows for other frames are an error).
std::vector<TruthFrame> parseTruthPoints(const std::string& csv, int frames, const std::string& source_name);

}  // namespace mmmsim::tracker

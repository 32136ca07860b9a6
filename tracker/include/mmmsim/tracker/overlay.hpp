#pragma once
// A picture of one tracked frame: the left image with the estimate's skeleton projected on it
// (green: head, shoulders, elbows, wrists, hands) and, when given, the ground truth (red), so a
// failure can be seen rather than read from error tables.
#include <opencv2/core.hpp>
#include <string>

#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/sequence.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

/// The estimate's point that corresponds to a ground-truth point (the evaluation's pairing).
Eigen::Vector3d estimatePoint(const HmcPose& estimate, TruthPoint point);

/// `left_bgr` (8-bit BGR, the camera's size) with the skeletons drawn and `caption` at the top.
/// `truth` may be null.
cv::Mat drawTrackedFrame(const cv::Mat& left_bgr, const PinholeCamera& left, const HmcPose& estimate, const TruthFrame* truth,
                         const std::string& caption);

}  // namespace mmmsim::tracker

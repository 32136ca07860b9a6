#pragma once
// Ground truth of one rendered stereo frame: the 3D positions of the SPEC §7 points in the world
// and in the left camera frame, their pixels in both images and whether each camera sees them.
#include <array>
#include <string>

#include "mmmsim/render/stereo_calibration.hpp"
#include "mmmsim/render/stereo_scene.hpp"

namespace mmmsim::render {

struct GtPointSample {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_left_m = Eigen::Vector3d::Zero();  ///< OpenCV frame of the left camera
  Eigen::Vector2d uv_left = Eigen::Vector2d::Zero();   ///< pixels (OpenCV convention); NaN behind the camera
  Eigen::Vector2d uv_right = Eigen::Vector2d::Zero();
  /// In the image and not hidden: the first surface on the ray from the optical centre to the
  /// point belongs to the point's own body, its parent, grandparent or a child (the surfaces
  /// around a joint centre), or lies beyond the point.
  bool visible_left = false, visible_right = false;
};

using FrameGroundTruth = std::array<GtPointSample, kGtPointCount>;

/// Ground truth of the state in `d` (after StereoScene::setPose).
FrameGroundTruth computeGroundTruth(const StereoScene& scene, const StereoCalibration& calibration, const mjData* d);

/// CSV header and one line per point of a frame (millimetres, pixels; shortest round-trip numbers).
std::string groundTruthCsvHeader();
std::string groundTruthCsvRows(int frame, double time_ms, const FrameGroundTruth& gt);

}  // namespace mmmsim::render

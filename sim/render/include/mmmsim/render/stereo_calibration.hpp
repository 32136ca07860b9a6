#pragma once
// A stereo pair's calibration in OpenCV's stereoCalibrate conventions, written as calibration.yml
// (cv::FileStorage YAML):
//   image_width, image_height, image_size [w, h]   pixels
//   K1, D1, K2, D2        camera matrices (pixels) and distortion (5 zeros: renders are ideal)
//   R, T                  x_right = R·x_left + T, T in millimetres ("units: mm")
//   E, F                  essential and fundamental matrices of R, T (T in mm)
//   baseline_mm           |T|
//   R_world_cam1, p_world_cam1, R_world_cam2, p_world_cam2   camera poses in the world (mm)
//   pixel_centres         "integer": pixel (u, v) has its centre at (u, v), row 0 is the top
// Camera frames are OpenCV's (x right, y down, z forward); the world is SPEC §1's.
#include <filesystem>
#include <string>

#include "mmmsim/render/pinhole.hpp"

namespace mmmsim::render {

struct StereoCalibration {
  PinholeCamera left, right;

  /// Rotation and translation (metres) from the left to the right camera frame.
  Eigen::Matrix3d R_right_left() const { return right.R_world_cam.transpose() * left.R_world_cam; }
  Eigen::Vector3d t_right_left_m() const { return right.R_world_cam.transpose() * (left.p_world_cam_m - right.p_world_cam_m); }
  double baselineM() const { return (right.p_world_cam_m - left.p_world_cam_m).norm(); }
};

/// The YAML text (deterministic: same calibration → same bytes).
std::string formatCalibrationYaml(const StereoCalibration& calibration);
/// Writes it atomically.
void writeCalibrationYaml(const std::filesystem::path& path, const StereoCalibration& calibration);
/// Reads a file written by writeCalibrationYaml (left/right intrinsics and world poses). Throws
/// InputError naming the file and the missing entry.
StereoCalibration readCalibrationYaml(const std::filesystem::path& path);

}  // namespace mmmsim::render

#pragma once
// A calibrated stereo pair as the tracker uses it: two ideal pinhole cameras (images are undistorted
// once per frame when the calibration has distortion), their poses in the tracking ("world") frame,
// projection and triangulation. Pixel coordinates follow OpenCV: (0, 0) is the centre of the top-left
// pixel, u to the right, v down. Camera frames follow OpenCV: x right, y down, z forward. Metres.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <filesystem>
#include <opencv2/core.hpp>
#include <string>

namespace mmmsim::tracker {

struct PinholeCamera {
  double fx = 1, fy = 1, cx = 0, cy = 0;
  int width = 0, height = 0;
  Eigen::Matrix3d R_cam_world = Eigen::Matrix3d::Identity();  ///< p_cam = R_cam_world·p_world + t_cam_world
  Eigen::Vector3d t_cam_world_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_centre_m = Eigen::Vector3d::Zero();  ///< optical centre in the world

  /// Sets the pose and updates the optical centre.
  void setPose(const Eigen::Matrix3d& R_cam_world, const Eigen::Vector3d& t_cam_world_m);
  /// Pixel of a world point; z_cam returns its depth (≤ 0 behind the camera).
  Eigen::Vector2d project(const Eigen::Vector3d& p_world_m, double* z_cam = nullptr) const {
    const Eigen::Vector3d p = R_cam_world * p_world_m + t_cam_world_m;
    if (z_cam) *z_cam = p.z();
    const double iz = 1.0 / p.z();
    return {fx * p.x() * iz + cx, fy * p.y() * iz + cy};
  }
  /// Unit viewing ray of a pixel, in the world frame.
  Eigen::Vector3d rayWorld(const Eigen::Vector2d& pixel) const;
  bool inImage(const Eigen::Vector2d& pixel, double margin = 0) const {
    return pixel.x() >= margin && pixel.y() >= margin && pixel.x() <= width - 1 - margin && pixel.y() <= height - 1 - margin;
  }
};

struct StereoRig {
  std::array<PinholeCamera, 2> camera;  ///< [0] left, [1] right
  /// The calibration as read (OpenCV matrices, for undistortion).
  cv::Mat K[2], D[2];
  bool distorted = false;  ///< some distortion coefficient ≠ 0: images are undistorted on input
  /// True when the file gave the left camera's pose in the world; otherwise the world frame is an
  /// assumed one (see readStereoCalibration).
  bool world_pose_known = false;
  double baseline_m = 0;

  /// Closest point between the two viewing rays (midpoint method); `gap_m` is their distance.
  Eigen::Vector3d triangulate(const Eigen::Vector2d& pixel_left, const Eigen::Vector2d& pixel_right, double* gap_m = nullptr) const;
};

/// Reads `calibration.yml` (OpenCV FileStorage): K1, D1, K2, D2, R, T (x_right = R·x_left + T),
/// image size, and — when present — the left camera's pose in the world. T and the pose
/// translation are in millimetres (metres are accepted when a `units: m` entry says so). Throws
/// InputError naming the file and the missing/bad entry.
StereoRig readStereoCalibration(const std::filesystem::path& path);

/// Builds a rig from ideal parameters (tests, synthetic sequences): both cameras fx = fy = f_px,
/// centred principal point, right camera `baseline_m` along the left camera's +x, left camera at
/// the given world pose.
StereoRig makeIdealRig(int width, int height, double f_px, double baseline_m, const Eigen::Matrix3d& R_world_cam0,
                       const Eigen::Vector3d& p_world_cam0_m);

}  // namespace mmmsim::tracker

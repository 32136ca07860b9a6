#pragma once
// The pinhole model of a MuJoCo camera in OpenCV's conventions.
//
// Intrinsics. MuJoCo 2.2.2 renders a symmetric frustum whose *vertical* field of view is the
// camera's fovy (cam_fovy for fixed cameras, vis.global.fovy for the free camera) and whose
// pixels are square, so fx = fy = (H/2) / tan(fovy/2).
// Pixel-centre convention: OpenCV's — pixel (column u, row v) covers [u−½, u+½] × [v−½, v+½]
// and its centre has integer coordinates (u, v); row 0 is the TOP row of the image. The
// principal point is therefore cx = W/2 − ½, cy = H/2 − ½. (In the "continuous" convention
// where pixel centres sit at u+½ it would be W/2, H/2.) No distortion: D = 0.
//
// Extrinsics. MuJoCo's camera frame (d->cam_xmat columns) is x right, y up, looking along −z;
// OpenCV's is x right, y down, z forward: R_world_cv = R_world_mj · diag(1, −1, −1).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>

struct mjModel_;
struct mjData_;
typedef struct mjModel_ mjModel;
typedef struct mjData_ mjData;

namespace mmmsim::render {

/// Camera intrinsics and pose. Lengths in metres.
struct PinholeCamera {
  int width = 640;   ///< image size in pixels
  int height = 480;
  double fovy_deg = 45;
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();  ///< OpenCV camera matrix (pixels)
  Eigen::Matrix3d R_world_cam = Eigen::Matrix3d::Identity();  ///< OpenCV camera axes in world
  Eigen::Vector3d p_world_cam_m = Eigen::Vector3d::Zero();    ///< optical centre in world

  /// A world point in this camera's OpenCV frame (metres).
  Eigen::Vector3d toCamera(const Eigen::Vector3d& p_world_m) const {
    return R_world_cam.transpose() * (p_world_m - p_world_cam_m);
  }
  /// Pixel (u, v) of a point in the OpenCV camera frame; nullopt behind the camera (z ≤ 0).
  std::optional<Eigen::Vector2d> projectCamera(const Eigen::Vector3d& p_cam_m) const;
  std::optional<Eigen::Vector2d> projectWorld(const Eigen::Vector3d& p_world_m) const {
    return projectCamera(toCamera(p_world_m));
  }
  /// Unit-z ray direction (z = 1) in the OpenCV camera frame through pixel (u, v).
  Eigen::Vector3d rayCamera(double u, double v) const;
  bool inImage(const Eigen::Vector2d& uv) const {
    return uv.x() > -0.5 && uv.y() > -0.5 && uv.x() < width - 0.5 && uv.y() < height - 0.5;
  }
};

/// K for an image of width × height pixels and a vertical field of view (degrees).
Eigen::Matrix3d intrinsicsFromFovy(double fovy_deg, int width, int height);

/// The pinhole model of fixed camera `camera_id` in the current state. `d` must have had
/// mj_kinematics + mj_comPos + mj_camlight (or mj_forward) run. Throws std::out_of_range for a
/// bad id.
PinholeCamera pinholeFromMujoco(const mjModel* m, const mjData* d, int camera_id, int width, int height);

/// R_world_cv = R_world_mj · diag(1, −1, −1).
Eigen::Matrix3d mujocoToOpenCvAxes(const Eigen::Matrix3d& R_world_mj);

}  // namespace mmmsim::render

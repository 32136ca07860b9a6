// Pinhole intrinsics/extrinsics of MuJoCo cameras (conventions in pinhole.hpp).
#include "mmmsim/render/pinhole.hpp"

#include <mujoco/mujoco.h>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mmmsim::render {

std::optional<Eigen::Vector2d> PinholeCamera::projectCamera(const Eigen::Vector3d& p_cam_m) const {
  if (p_cam_m.z() <= 0) return std::nullopt;
  const Eigen::Vector3d h = K * (p_cam_m / p_cam_m.z());
  return Eigen::Vector2d(h.x(), h.y());
}

Eigen::Vector3d PinholeCamera::rayCamera(double u, double v) const {
  return {(u - K(0, 2)) / K(0, 0), (v - K(1, 2)) / K(1, 1), 1.0};
}

Eigen::Matrix3d intrinsicsFromFovy(double fovy_deg, int width, int height) {
  const double f_px = 0.5 * height / std::tan(0.5 * fovy_deg * std::numbers::pi / 180.0);
  Eigen::Matrix3d K = Eigen::Matrix3d::Identity();
  K(0, 0) = f_px;
  K(1, 1) = f_px;
  K(0, 2) = 0.5 * width - 0.5;
  K(1, 2) = 0.5 * height - 0.5;
  return K;
}

Eigen::Matrix3d mujocoToOpenCvAxes(const Eigen::Matrix3d& R_world_mj) {
  return R_world_mj * Eigen::Vector3d(1, -1, -1).asDiagonal();
}

PinholeCamera pinholeFromMujoco(const mjModel* m, const mjData* d, int camera_id, int width, int height) {
  if (camera_id < 0 || camera_id >= m->ncam)
    throw std::out_of_range("camera id " + std::to_string(camera_id) + " out of range");
  PinholeCamera cam;
  cam.width = width;
  cam.height = height;
  cam.fovy_deg = m->cam_fovy[camera_id];
  cam.K = intrinsicsFromFovy(cam.fovy_deg, width, height);
  // cam_xmat is row-major; Eigen's Map with RowMajor reads it as written.
  const Eigen::Map<const Eigen::Matrix<mjtNum, 3, 3, Eigen::RowMajor>> R_world_mj(d->cam_xmat + 9 * camera_id);
  cam.R_world_cam = mujocoToOpenCvAxes(R_world_mj);
  cam.p_world_cam_m = Eigen::Map<const Eigen::Vector3d>(d->cam_xpos + 3 * camera_id);
  return cam;
}

}  // namespace mmmsim::render

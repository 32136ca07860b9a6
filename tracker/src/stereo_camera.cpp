#include "mmmsim/tracker/stereo_camera.hpp"

#include <cmath>
#include <opencv2/core/eigen.hpp>

#include "mmmsim/core/error.hpp"

namespace mmmsim::tracker {

void PinholeCamera::setPose(const Eigen::Matrix3d& R, const Eigen::Vector3d& t) {
  R_cam_world = R;
  t_cam_world_m = t;
  p_world_centre_m = -R.transpose() * t;
}

Eigen::Vector3d PinholeCamera::rayWorld(const Eigen::Vector2d& pixel) const {
  const Eigen::Vector3d d_cam((pixel.x() - cx) / fx, (pixel.y() - cy) / fy, 1.0);
  return (R_cam_world.transpose() * d_cam).normalized();
}

Eigen::Vector3d StereoRig::triangulate(const Eigen::Vector2d& pl, const Eigen::Vector2d& pr, double* gap_m) const {
  const Eigen::Vector3d o0 = camera[0].p_world_centre_m, o1 = camera[1].p_world_centre_m;
  const Eigen::Vector3d d0 = camera[0].rayWorld(pl), d1 = camera[1].rayWorld(pr);
  // Minimise |o0 + a d0 − (o1 + b d1)|².
  const Eigen::Vector3d w = o0 - o1;
  const double b01 = d0.dot(d1), e0 = d0.dot(w), e1 = d1.dot(w);
  const double den = 1.0 - b01 * b01;
  double a = 0, b = 0;
  if (den > 1e-12) {
    a = (b01 * e1 - e0) / den;
    b = (e1 - b01 * e0) / den;
  }
  const Eigen::Vector3d q0 = o0 + a * d0, q1 = o1 + b * d1;
  if (gap_m) *gap_m = (q0 - q1).norm();
  return 0.5 * (q0 + q1);
}

namespace {

cv::Mat readMatrix(const cv::FileStorage& fs, const std::string& file, const std::vector<std::string>& names, bool required) {
  for (const std::string& n : names) {
    cv::FileNode node = fs[n];
    if (node.empty()) continue;
    cv::Mat m;
    try {
      node >> m;
    } catch (const cv::Exception&) {
      throw InputError(file, 0, 0, "entry '" + n + "' is not a matrix");
    }
    if (m.empty()) throw InputError(file, 0, 0, "entry '" + n + "' is empty");
    m.convertTo(m, CV_64F);
    return m;
  }
  if (required) throw InputError(file, 0, 0, "missing entry '" + names.front() + "'");
  return {};
}

void requireShape(const cv::Mat& m, int rows, int cols, const std::string& file, const std::string& name) {
  if (m.rows * m.cols != rows * cols) throw InputError(file, 0, 0, "entry '" + name + "' must have " + std::to_string(rows * cols) + " elements");
}

}  // namespace

StereoRig readStereoCalibration(const std::filesystem::path& path) {
  const std::string file = path.string();
  if (!std::filesystem::exists(path)) throw InputError(file, 0, 0, "calibration file not found");
  cv::FileStorage fs;
  try {
    fs.open(file, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError(file, 0, 0, std::string("not an OpenCV FileStorage file: ") + e.what());
  }
  if (!fs.isOpened()) throw InputError(file, 0, 0, "cannot be opened as an OpenCV FileStorage file");

  StereoRig rig;
  rig.K[0] = readMatrix(fs, file, {"K1", "M1", "camera_matrix_left"}, true);
  rig.K[1] = readMatrix(fs, file, {"K2", "M2", "camera_matrix_right"}, true);
  rig.D[0] = readMatrix(fs, file, {"D1"}, false);
  rig.D[1] = readMatrix(fs, file, {"D2"}, false);
  const cv::Mat R = readMatrix(fs, file, {"R"}, true);
  const cv::Mat T = readMatrix(fs, file, {"T"}, true);
  requireShape(rig.K[0], 3, 3, file, "K1");
  requireShape(rig.K[1], 3, 3, file, "K2");
  requireShape(R, 3, 3, file, "R");
  requireShape(T, 3, 1, file, "T");
  for (int i = 0; i < 2; ++i) {
    if (rig.D[i].empty()) rig.D[i] = cv::Mat::zeros(1, 5, CV_64F);
    if (cv::countNonZero(rig.D[i] != 0) > 0) rig.distorted = true;
  }

  // Image size: "image_size" / "imageSize" as [w, h], or image_width / image_height.
  int width = 0, height = 0;
  for (const char* key : {"image_size", "imageSize", "image size", "size"}) {
    cv::FileNode n = fs[key];
    if (n.empty()) continue;
    if (n.isSeq() && n.size() == 2) {
      width = static_cast<int>(n[0]);
      height = static_cast<int>(n[1]);
    } else if (n.isMap()) {
      width = static_cast<int>(n["width"]);
      height = static_cast<int>(n["height"]);
    } else {
      cv::Mat m;
      n >> m;
      if (m.total() == 2) {
        m.convertTo(m, CV_64F);
        width = static_cast<int>(m.at<double>(0));
        height = static_cast<int>(m.at<double>(1));
      }
    }
    break;
  }
  if (width <= 0 || height <= 0) {
    if (!fs["image_width"].empty()) width = static_cast<int>(fs["image_width"]);
    if (!fs["image_height"].empty()) height = static_cast<int>(fs["image_height"]);
  }
  if (width <= 0 || height <= 0) throw InputError(file, 0, 0, "missing or invalid image size (image_size: [width, height])");

  std::string units;
  if (!fs["units"].empty()) fs["units"] >> units;
  const double to_m = (units == "m" || units == "metres" || units == "meters") ? 1.0 : 1e-3;

  Eigen::Matrix3d R_right_left;
  Eigen::Vector3d t_right_left;
  cv::cv2eigen(R, R_right_left);
  for (int i = 0; i < 3; ++i) t_right_left[i] = T.at<double>(i) * to_m;
  rig.baseline_m = t_right_left.norm();
  if (!(rig.baseline_m > 0) || !std::isfinite(rig.baseline_m)) throw InputError(file, 0, 0, "T must be a finite non-zero baseline");

  // Left camera in the world: R_world_cam1 (3×3) and p_world_cam1 (mm), or the inverse pair
  // R_cam1_world / t_cam1_world. Without them the world is the left camera frame turned to
  // SPEC axes (x right, y forward = optical axis, z up).
  Eigen::Matrix3d R_cam0_world;
  Eigen::Vector3d t_cam0_world;
  const cv::Mat Rw = readMatrix(fs, file, {"R_world_cam1", "R_world_left"}, false);
  const cv::Mat pw = readMatrix(fs, file, {"p_world_cam1", "t_world_cam1", "p_world_left"}, false);
  const cv::Mat Rc = readMatrix(fs, file, {"R_cam1_world"}, false);
  const cv::Mat tc = readMatrix(fs, file, {"t_cam1_world"}, false);
  if (!Rw.empty() && !pw.empty()) {
    requireShape(Rw, 3, 3, file, "R_world_cam1");
    requireShape(pw, 3, 1, file, "p_world_cam1");
    Eigen::Matrix3d R_world_cam0;
    cv::cv2eigen(Rw, R_world_cam0);
    Eigen::Vector3d p(pw.at<double>(0), pw.at<double>(1), pw.at<double>(2));
    p *= to_m;
    R_cam0_world = R_world_cam0.transpose();
    t_cam0_world = -R_cam0_world * p;
    rig.world_pose_known = true;
  } else if (!Rc.empty() && !tc.empty()) {
    requireShape(Rc, 3, 3, file, "R_cam1_world");
    requireShape(tc, 3, 1, file, "t_cam1_world");
    cv::cv2eigen(Rc, R_cam0_world);
    t_cam0_world = Eigen::Vector3d(tc.at<double>(0), tc.at<double>(1), tc.at<double>(2)) * to_m;
    rig.world_pose_known = true;
  } else {
    // camera x = world x, camera y (down) = −world z, camera z (forward) = world y.
    R_cam0_world << 1, 0, 0, 0, 0, -1, 0, 1, 0;
    t_cam0_world.setZero();
  }

  for (int i = 0; i < 2; ++i) {
    PinholeCamera& c = rig.camera[i];
    c.fx = rig.K[i].at<double>(0, 0);
    c.fy = rig.K[i].at<double>(1, 1);
    c.cx = rig.K[i].at<double>(0, 2);
    c.cy = rig.K[i].at<double>(1, 2);
    c.width = width;
    c.height = height;
    if (!(c.fx > 0 && c.fy > 0)) throw InputError(file, 0, 0, "focal lengths in K" + std::to_string(i + 1) + " must be positive");
  }
  rig.camera[0].setPose(R_cam0_world, t_cam0_world);
  rig.camera[1].setPose(R_right_left * R_cam0_world, R_right_left * t_cam0_world + t_right_left);
  return rig;
}

StereoRig makeIdealRig(int width, int height, double f_px, double baseline_m, const Eigen::Matrix3d& R_world_cam0,
                       const Eigen::Vector3d& p_world_cam0_m) {
  StereoRig rig;
  for (int i = 0; i < 2; ++i) {
    PinholeCamera& c = rig.camera[i];
    c.fx = c.fy = f_px;
    c.cx = 0.5 * width - 0.5;
    c.cy = 0.5 * height - 0.5;
    c.width = width;
    c.height = height;
    rig.K[i] = (cv::Mat_<double>(3, 3) << f_px, 0, c.cx, 0, f_px, c.cy, 0, 0, 1);
    rig.D[i] = cv::Mat::zeros(1, 5, CV_64F);
  }
  const Eigen::Matrix3d R_cam0_world = R_world_cam0.transpose();
  rig.camera[0].setPose(R_cam0_world, -R_cam0_world * p_world_cam0_m);
  rig.camera[1].setPose(R_cam0_world, -R_cam0_world * p_world_cam0_m - Eigen::Vector3d(baseline_m, 0, 0));
  rig.baseline_m = baseline_m;
  rig.world_pose_known = true;
  return rig;
}

}  // namespace mmmsim::tracker

// calibration.yml in OpenCV FileStorage layout (see stereo_calibration.hpp).
#include "mmmsim/render/stereo_calibration.hpp"

#include <opencv2/core.hpp>
#include <opencv2/core/eigen.hpp>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::render {
namespace {

cv::Mat toMat(const Eigen::MatrixXd& m) {
  cv::Mat out;
  cv::eigen2cv(m, out);
  return out;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& t) {
  Eigen::Matrix3d S;
  S << 0, -t.z(), t.y(), t.z(), 0, -t.x(), -t.y(), t.x(), 0;
  return S;
}

cv::Mat readMatrix(const cv::FileStorage& fs, const std::string& file, const char* key, int rows, int cols) {
  cv::Mat m;
  fs[key] >> m;
  if (m.empty()) throw InputError(file, 0, 0, std::string("missing matrix '") + key + "'");
  if (m.rows != rows || m.cols != cols)
    throw InputError(file, 0, 0, std::string("'") + key + "' must be " + std::to_string(rows) + "x" + std::to_string(cols));
  m.convertTo(m, CV_64F);
  return m;
}

}  // namespace

std::string formatCalibrationYaml(const StereoCalibration& c) {
  cv::FileStorage fs(".yml", cv::FileStorage::WRITE | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML);
  const Eigen::Matrix3d R = c.R_right_left();
  const Eigen::Vector3d T_mm = 1000.0 * c.t_right_left_m();
  const Eigen::Matrix3d E = skew(T_mm) * R;
  const Eigen::Matrix3d F = c.right.K.inverse().transpose() * E * c.left.K.inverse();
  fs << "image_width" << c.left.width << "image_height" << c.left.height;
  fs << "image_size" << "[" << c.left.width << c.left.height << "]";
  fs << "units" << "mm";
  fs << "pixel_centres" << "integer";
  fs << "K1" << toMat(c.left.K) << "D1" << cv::Mat::zeros(1, 5, CV_64F);
  fs << "K2" << toMat(c.right.K) << "D2" << cv::Mat::zeros(1, 5, CV_64F);
  fs << "R" << toMat(R) << "T" << toMat(T_mm);
  fs << "E" << toMat(E) << "F" << toMat(F);
  fs << "baseline_mm" << 1000.0 * c.baselineM();
  fs << "fovy_deg" << c.left.fovy_deg;
  fs << "R_world_cam1" << toMat(c.left.R_world_cam) << "p_world_cam1" << toMat(1000.0 * c.left.p_world_cam_m);
  fs << "R_world_cam2" << toMat(c.right.R_world_cam) << "p_world_cam2" << toMat(1000.0 * c.right.p_world_cam_m);
  return fs.releaseAndGetString();
}

void writeCalibrationYaml(const std::filesystem::path& path, const StereoCalibration& calibration) {
  writeFileAtomically(path, formatCalibrationYaml(calibration));
}

StereoCalibration readCalibrationYaml(const std::filesystem::path& path) {
  const std::string file = path.string();
  cv::FileStorage fs;
  try {
    fs.open(file, cv::FileStorage::READ);
  } catch (const cv::Exception& e) {
    throw InputError(file, 0, 0, std::string("not an OpenCV FileStorage file: ") + e.what());
  }
  if (!fs.isOpened()) throw InputError(file, 0, 0, "cannot be opened");
  StereoCalibration c;
  const int width = static_cast<int>(fs["image_width"]), height = static_cast<int>(fs["image_height"]);
  if (width <= 0 || height <= 0) throw InputError(file, 0, 0, "missing image_width/image_height");
  PinholeCamera* cams[2] = {&c.left, &c.right};
  const char* K_keys[2] = {"K1", "K2"};
  const char* R_keys[2] = {"R_world_cam1", "R_world_cam2"};
  const char* p_keys[2] = {"p_world_cam1", "p_world_cam2"};
  for (int i = 0; i < 2; ++i) {
    PinholeCamera& cam = *cams[i];
    cam.width = width;
    cam.height = height;
    cv::cv2eigen(readMatrix(fs, file, K_keys[i], 3, 3), cam.K);
    cv::cv2eigen(readMatrix(fs, file, R_keys[i], 3, 3), cam.R_world_cam);
    Eigen::Vector3d p_mm;
    cv::cv2eigen(readMatrix(fs, file, p_keys[i], 3, 1), p_mm);
    cam.p_world_cam_m = p_mm / 1000.0;
    if (!fs["fovy_deg"].empty()) cam.fovy_deg = static_cast<double>(fs["fovy_deg"]);
  }
  return c;
}

}  // namespace mmmsim::render

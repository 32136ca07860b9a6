// Calibration reading, projection and triangulation of the tracker's stereo rig.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <opencv2/core.hpp>

#include "mmmsim/core/error.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

using namespace mmmsim;
using namespace mmmsim::tracker;
namespace fs = std::filesystem;

namespace {

fs::path tempFile(const std::string& name) { return fs::temp_directory_path() / ("mmmsim_tracker_" + std::to_string(::getpid()) + "_" + name); }

// A calibration like mmmsim render's: 93 mm baseline, left camera 1.5 m up looking along +y.
void writeCalibration(const fs::path& p, bool with_world_pose) {
  cv::FileStorage fs(p.string(), cv::FileStorage::WRITE);
  fs << "image_width" << 640 << "image_height" << 480;
  fs << "image_size" << std::vector<int>{640, 480};
  fs << "units" << "mm";
  const cv::Mat K = (cv::Mat_<double>(3, 3) << 532.8, 0, 319.5, 0, 532.8, 239.5, 0, 0, 1);
  fs << "K1" << K << "D1" << cv::Mat::zeros(1, 5, CV_64F) << "K2" << K << "D2" << cv::Mat::zeros(1, 5, CV_64F);
  fs << "R" << cv::Mat::eye(3, 3, CV_64F) << "T" << (cv::Mat_<double>(3, 1) << -93.0, 0, 0);
  if (with_world_pose) {
    // OpenCV camera axes in the world: x = world x, y = −world z, z = world y.
    fs << "R_world_cam1" << (cv::Mat_<double>(3, 3) << 1, 0, 0, 0, 0, 1, 0, -1, 0);
    fs << "p_world_cam1" << (cv::Mat_<double>(3, 1) << 0, 0, 1500);
  }
}

}  // namespace

TEST(TrackerStereoCamera, ReadsRenderStyleCalibrationAndProjects) {
  const fs::path p = tempFile("calib.yml");
  writeCalibration(p, true);
  const StereoRig rig = readStereoCalibration(p);
  fs::remove(p);
  EXPECT_TRUE(rig.world_pose_known);
  EXPECT_FALSE(rig.distorted);
  EXPECT_NEAR(rig.baseline_m, 0.093, 1e-12);
  EXPECT_EQ(rig.camera[0].width, 640);
  // A point 2 m ahead at the camera height projects to the principal point in the left image and
  // 532.8 · 0.093 / 2 px to its left in the right image.
  const Eigen::Vector3d p_world(0, 2.0, 1.5);
  const Eigen::Vector2d l = rig.camera[0].project(p_world), r = rig.camera[1].project(p_world);
  EXPECT_NEAR(l.x(), 319.5, 1e-9);
  EXPECT_NEAR(l.y(), 239.5, 1e-9);
  EXPECT_NEAR(l.x() - r.x(), 532.8 * 0.093 / 2.0, 1e-9);
  // Up in the world is up in the image.
  EXPECT_LT(rig.camera[0].project(Eigen::Vector3d(0, 2.0, 1.8)).y(), 239.5);
  // Triangulation inverts the projection.
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0.3, 2.4, 1.1), Eigen::Vector3d(-0.5, 1.6, 1.9)}) {
    double gap = 1;
    const Eigen::Vector3d t = rig.triangulate(rig.camera[0].project(q), rig.camera[1].project(q), &gap);
    EXPECT_LT((t - q).norm(), 1e-9);
    EXPECT_LT(gap, 1e-9);
  }
}

TEST(TrackerStereoCamera, WithoutWorldPoseTheLeftCameraDefinesTheWorld) {
  const fs::path p = tempFile("calib_nopose.yml");
  writeCalibration(p, false);
  const StereoRig rig = readStereoCalibration(p);
  fs::remove(p);
  EXPECT_FALSE(rig.world_pose_known);
  EXPECT_LT(rig.camera[0].p_world_centre_m.norm(), 1e-12);
  // world y is the optical axis, z up.
  EXPECT_NEAR(rig.camera[0].project(Eigen::Vector3d(0, 3, 0)).x(), 319.5, 1e-9);
  EXPECT_LT(rig.camera[0].project(Eigen::Vector3d(0, 3, 0.5)).y(), 239.5);
}

TEST(TrackerStereoCamera, BadCalibrationIsAnInputErrorNamingTheFile) {
  const fs::path p = tempFile("calib_bad.yml");
  {
    cv::FileStorage fs(p.string(), cv::FileStorage::WRITE);
    fs << "image_size" << std::vector<int>{640, 480};
    fs << "K1" << cv::Mat::eye(3, 3, CV_64F);
  }
  try {
    readStereoCalibration(p);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(p.string()), std::string::npos);
    EXPECT_NE(std::string(e.what()).find("K2"), std::string::npos);
  }
  fs::remove(p);
  EXPECT_THROW(readStereoCalibration(tempFile("does_not_exist.yml")), InputError);
  {
    std::ofstream out(p);
    out << "this is: [not, a, calibration";
  }
  EXPECT_THROW(readStereoCalibration(p), InputError);
  fs::remove(p);
}

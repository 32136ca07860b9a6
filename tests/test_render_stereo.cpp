// Acceptance of the synthetic stereo (SPEC §7, issue 8) on the stereo scenarios of
// scenarios/stereo/ (every frame for the marker projections, a few frames for the rest):
//  - small marker spheres rendered at the ground-truth points land within 1 px (in fact within
//    0.3 px) of cv::projectPoints of the ground truth with the written calibration.yml;
//  - triangulating the ground-truth pixels with calibration.yml recovers the 3D points (< 2 mm);
//  - rendered depth agrees with mj_ray on the human within 2 mm (non-grazing pixels).
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>
#include <unistd.h>
#include <opencv2/calib3d.hpp>
#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/ground_truth.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/render/ray_cast.hpp"
#include "mmmsim/render/stereo_calibration.hpp"
#include "mmmsim/render/stereo_scenario.hpp"
#include "mmmsim/render/stereo_scene.hpp"

using namespace mmmsim;
using namespace mmmsim::render;
namespace fs = std::filesystem;

namespace {

const char* kScenarios[] = {"wave_2m", "reach_1p6m", "walk_sideways_2p8m"};
constexpr double kMarkerRadius_m = 0.02;

GlContext& gl() {
  static std::unique_ptr<GlContext> context = GlContext::create();
  return *context;
}

/// The calibration as OpenCV reads it back from calibration.yml.
struct CvCalibration {
  cv::Mat K1, D1, K2, D2, R, T;
};

CvCalibration writeAndRead(const StereoCalibration& calibration, const std::string& name) {
  const fs::path path = fs::temp_directory_path() / ("mmmsim_test_calib_" + std::to_string(getpid()) + "_" + name + ".yml");
  writeCalibrationYaml(path, calibration);
  cv::FileStorage file(path.string(), cv::FileStorage::READ);
  CvCalibration c;
  file["K1"] >> c.K1;
  file["D1"] >> c.D1;
  file["K2"] >> c.K2;
  file["D2"] >> c.D2;
  file["R"] >> c.R;
  file["T"] >> c.T;
  fs::remove(path);
  return c;
}

/// Centre of the image ellipse of a sphere (centre p_cam, radius r, same units), projected with
/// cv::projectPoints: the silhouette of a sphere is centred at c_xy·c_z/(c_z² − r²), i.e. at the
/// projection of (k·c_x, k·c_y, c_z) with k = c_z²/(c_z² − r²).
cv::Point2d sphereImageCentre(const cv::Vec3d& p_cam, double r, const cv::Mat& K, const cv::Mat& D) {
  const double k = p_cam[2] * p_cam[2] / (p_cam[2] * p_cam[2] - r * r);
  std::vector<cv::Point3d> object{{k * p_cam[0], k * p_cam[1], p_cam[2]}};
  std::vector<cv::Point2d> image;
  cv::projectPoints(object, cv::Vec3d(0, 0, 0), cv::Vec3d(0, 0, 0), K, D, image);
  return image[0];
}

struct MarkerStats {
  double worst_px = 0;
  int measured = 0;
  double worst_triangulated_mm = 0, worst_triangulated_at_m = 0;
};

}  // namespace

class RenderStereo : public ::testing::TestWithParam<const char*> {};

TEST_P(RenderStereo, MarkersLandWhereTheCalibrationProjectsTheGroundTruth) {
  gl();
  const StereoScenario scenario = loadStereoScenario(fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo" / (std::string(GetParam()) + ".json"));
  StereoSceneOptions options;
  options.ground_truth_markers = true;
  options.marker_radius_m = kMarkerRadius_m;
  const StereoScene scene = buildStereoScene(scenario, options);
  const Motion motion = worldMotion(scenario);
  sim::Data data(scene.model);
  RenderSettings settings;
  settings.width = scenario.cameras.width;
  settings.height = scenario.cameras.height;
  settings.geom_groups = {kMarkerGroup};  // only the markers: they are never hidden by the body
  OffscreenRenderer renderer(scene.model.get(), settings);

  scene.setPose(data.get(), motion.frames.row(0).data());
  const StereoCalibration calibration{
      pinholeFromMujoco(scene.model.get(), data.get(), scene.left_camera, settings.width, settings.height),
      pinholeFromMujoco(scene.model.get(), data.get(), scene.right_camera, settings.width, settings.height)};
  const CvCalibration cv_cal = writeAndRead(calibration, scenario.name);
  cv::Matx33d R_right_left;
  cv::Vec3d T_right_left_mm;
  cv_cal.R.copyTo(R_right_left);
  cv_cal.T.copyTo(T_right_left_mm);
  cv::Mat P1 = cv::Mat::zeros(3, 4, CV_64F), P2;
  cv_cal.K1.copyTo(P1.colRange(0, 3));
  cv::hconcat(cv_cal.R, cv_cal.T, P2);
  P2 = cv_cal.K2 * P2;

  MarkerStats stats;
  RenderedImages images;
  const int n = motion.frameCount();
  for (int f = 0; f < n; ++f) {  // every frame: the acceptance asks for every visible point
    scene.setPose(data.get(), motion.frames.row(f).data());
    const FrameGroundTruth gt = computeGroundTruth(scene, calibration, data.get());
    std::array<std::array<std::optional<cv::Point2d>, kGtPointCount>, 2> measured;
    for (int side = 0; side < 2; ++side) {
      renderer.render(data.get(), side == 0 ? scene.left_camera : scene.right_camera, {false, false, true}, images);
      const cv::Mat& K = side == 0 ? cv_cal.K1 : cv_cal.K2;
      const cv::Mat& D = side == 0 ? cv_cal.D1 : cv_cal.D2;
      // Expected centres and image radii of all markers in this camera.
      std::array<cv::Point2d, kGtPointCount> expected;
      std::array<double, kGtPointCount> radius_px;
      for (int p = 0; p < kGtPointCount; ++p) {
        const Eigen::Vector3d& q = gt[static_cast<size_t>(p)].p_left_m;
        cv::Vec3d p_cam_mm(1000 * q.x(), 1000 * q.y(), 1000 * q.z());
        if (side == 1) p_cam_mm = R_right_left * p_cam_mm + T_right_left_mm;
        expected[static_cast<size_t>(p)] = sphereImageCentre(p_cam_mm, 1000 * kMarkerRadius_m, K, D);
        radius_px[static_cast<size_t>(p)] = K.at<double>(0, 0) * kMarkerRadius_m * 1000 / p_cam_mm[2];
      }
      for (int p = 0; p < kGtPointCount; ++p) {
        const cv::Point2d e = expected[static_cast<size_t>(p)];
        const double r = radius_px[static_cast<size_t>(p)];
        // Only markers fully in the image and not overlapping another marker's disc.
        bool clear = e.x - r > 1 && e.y - r > 1 && e.x + r < settings.width - 2 && e.y + r < settings.height - 2;
        for (int o = 0; o < kGtPointCount && clear; ++o)
          if (o != p && cv::norm(expected[static_cast<size_t>(o)] - e) < r + radius_px[static_cast<size_t>(o)] + 2) clear = false;
        if (!clear) continue;
        const cv::Mat mask = images.geom_id == scene.marker_geoms[static_cast<size_t>(p)];
        const cv::Moments m = cv::moments(mask, true);
        ASSERT_GT(m.m00, 0.7 * M_PI * r * r) << scenario.name << " frame " << f << " " << gtPointName(p);
        const cv::Point2d centroid(m.m10 / m.m00, m.m01 / m.m00);
        const double error = cv::norm(centroid - e);
        EXPECT_LT(error, 1.0) << scenario.name << " frame " << f << " side " << side << " " << gtPointName(p);
        stats.worst_px = std::max(stats.worst_px, error);
        ++stats.measured;
        measured[static_cast<size_t>(side)][static_cast<size_t>(p)] = centroid;
      }
    }
    // Triangulating the measured centroids (not the ground-truth pixels): how well a perfect
    // detector could do on these images.
    for (int p = 0; p < kGtPointCount; ++p) {
      const auto& l = measured[0][static_cast<size_t>(p)];
      const auto& r = measured[1][static_cast<size_t>(p)];
      if (!l || !r) continue;
      cv::Mat X;
      cv::triangulatePoints(P1, P2, cv::Mat(cv::Vec2d(l->x, l->y)), cv::Mat(cv::Vec2d(r->x, r->y)), X);
      const cv::Vec3d q(X.at<double>(0) / X.at<double>(3), X.at<double>(1) / X.at<double>(3), X.at<double>(2) / X.at<double>(3));
      const Eigen::Vector3d& g = gt[static_cast<size_t>(p)].p_left_m;
      const double error_mm = cv::norm(q - cv::Vec3d(1000 * g.x(), 1000 * g.y(), 1000 * g.z()));
      // Disparity noise δ gives a depth error z²·δ/(f·b); the centroids of ~5 px discs are good to
      // ~0.1–0.2 px, so bound it at a 0.4 px disparity error (~50 mm at 2.7 m).
      const double bound_mm = 1000 * g.z() * g.z() * 0.4 / (cv_cal.K1.at<double>(0, 0) * 0.093);
      EXPECT_LT(error_mm, bound_mm) << scenario.name << " frame " << f << " " << gtPointName(p);
      stats.worst_triangulated_mm = std::max(stats.worst_triangulated_mm, error_mm);
      stats.worst_triangulated_at_m = std::max(stats.worst_triangulated_at_m, g.z());
    }
  }
  EXPECT_GE(stats.measured, n * 2 * 4) << "too few clear markers to judge";
  // A half-pixel convention error would show as ≥ 0.5 px.
  EXPECT_LT(stats.worst_px, 0.3) << scenario.name;
  RecordProperty("worst_marker_error_px", std::to_string(stats.worst_px));
  std::printf("%s: %d marker centroids, worst %.3f px from projectPoints; triangulated centroids worst %.2f mm (points up to %.2f m)\n",
              scenario.name.c_str(), stats.measured, stats.worst_px, stats.worst_triangulated_mm, stats.worst_triangulated_at_m);
}

TEST_P(RenderStereo, TriangulatingGroundTruthPixelsRecoversThePoints) {
  const StereoScenario scenario = loadStereoScenario(fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo" / (std::string(GetParam()) + ".json"));
  const StereoScene scene = buildStereoScene(scenario);
  const Motion motion = worldMotion(scenario);
  sim::Data data(scene.model);
  scene.setPose(data.get(), motion.frames.row(0).data());
  const StereoCalibration calibration{
      pinholeFromMujoco(scene.model.get(), data.get(), scene.left_camera, scenario.cameras.width, scenario.cameras.height),
      pinholeFromMujoco(scene.model.get(), data.get(), scene.right_camera, scenario.cameras.width, scenario.cameras.height)};
  const CvCalibration c = writeAndRead(calibration, scenario.name + "_tri");
  cv::Mat P1 = cv::Mat::zeros(3, 4, CV_64F), P2(3, 4, CV_64F);
  c.K1.copyTo(P1.colRange(0, 3));
  cv::hconcat(c.R, c.T, P2);
  P2 = c.K2 * P2;
  double worst_mm = 0;
  int n = 0;
  for (int f = 0; f < motion.frameCount(); f += 5) {
    scene.setPose(data.get(), motion.frames.row(f).data());
    const FrameGroundTruth gt = computeGroundTruth(scene, calibration, data.get());
    for (const GtPointSample& s : gt) {
      cv::Mat left = (cv::Mat_<double>(2, 1) << s.uv_left.x(), s.uv_left.y());
      cv::Mat right = (cv::Mat_<double>(2, 1) << s.uv_right.x(), s.uv_right.y());
      cv::Mat X;
      cv::triangulatePoints(P1, P2, left, right, X);
      const cv::Vec3d p(X.at<double>(0) / X.at<double>(3), X.at<double>(1) / X.at<double>(3), X.at<double>(2) / X.at<double>(3));
      const double error = cv::norm(p - cv::Vec3d(1000 * s.p_left_m.x(), 1000 * s.p_left_m.y(), 1000 * s.p_left_m.z()));
      ASSERT_LT(s.p_left_m.z(), 3.5);
      EXPECT_LT(error, 2.0) << scenario.name << " frame " << f;
      worst_mm = std::max(worst_mm, error);
      ++n;
    }
  }
  EXPECT_GT(n, 50);
  std::printf("%s: %d points triangulated from ground-truth pixels, worst %.2g mm\n", scenario.name.c_str(), n, worst_mm);
}

TEST_P(RenderStereo, DepthAgreesWithRayCastOnTheHuman) {
  gl();
  const StereoScenario scenario = loadStereoScenario(fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo" / (std::string(GetParam()) + ".json"));
  const StereoScene scene = buildStereoScene(scenario);
  const Motion motion = worldMotion(scenario);
  sim::Data data(scene.model);
  RenderSettings settings;
  settings.width = scenario.cameras.width;
  settings.height = scenario.cameras.height;
  settings.geom_groups = kSceneGroups;
  OffscreenRenderer renderer(scene.model.get(), settings);
  const mjModel* m = scene.model.get();
  mjtByte groups[mjNGROUP] = {0};
  for (int g : kSceneGroups) groups[g] = 1;
  RenderedImages images;
  double worst = 0;
  int compared = 0;
  for (int f : {0, motion.frameCount() / 2}) {
    scene.setPose(data.get(), motion.frames.row(f).data());
    renderer.render(data.get(), scene.left_camera, {false, true, true}, images);
    const PinholeCamera cam = pinholeFromMujoco(m, data.get(), scene.left_camera, settings.width, settings.height);
    // True z-depth through pixel (u, v), starting 0.15 m out (past the robot's own head shell).
    auto trueDepth = [&](double u, double v, int* geom) {
      const Eigen::Vector3d dir = cam.R_world_cam * cam.rayCamera(u, v);
      const Eigen::Vector3d from = cam.p_world_cam_m + 0.15 * dir;
      const double t = castRay(m, data.get(), from.data(), dir.data(), groups, 1, -1, geom);
      return t < 0 ? -1.0 : 0.15 + t;
    };
    for (int v = 3; v < settings.height - 3; v += 4)
      for (int u = 3; u < settings.width - 3; u += 4) {
        const int id = images.geom_id.at<int>(v, u);
        if (id < 0 || !scene.isHumanBody(m->geom_bodyid[id])) continue;
        int geom = -1, g1, g2, g3, g4;
        const double t = trueDepth(u, v, &geom);
        if (geom != id || t < 1.0 || t > 3.0) continue;
        const double du = trueDepth(u + 1, v, &g1) - trueDepth(u - 1, v, &g2);
        const double dv = trueDepth(u, v + 1, &g3) - trueDepth(u, v - 1, &g4);
        if (g1 != geom || g2 != geom || g3 != geom || g4 != geom) continue;  // near an edge
        if (std::hypot(du, dv) / (2.0 * t / cam.K(0, 0)) > std::tan(60.0 * M_PI / 180.0)) continue;  // grazing
        const double error = std::abs(t - images.depth_m.at<float>(v, u));
        EXPECT_LT(error, 0.002) << scenario.name << " frame " << f << " pixel " << u << "," << v << " at " << t << " m";
        worst = std::max(worst, error);
        ++compared;
      }
  }
  EXPECT_GT(compared, 300);
  std::printf("%s: depth vs mj_ray on %d human pixels, worst %.2f mm\n", scenario.name.c_str(), compared, 1000 * worst);
}

INSTANTIATE_TEST_SUITE_P(Scenarios, RenderStereo, ::testing::ValuesIn(kScenarios));

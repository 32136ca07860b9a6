// Per-frame ground truth of stereo sequences (see ground_truth.hpp).
#include "mmmsim/render/ground_truth.hpp"

#include <cmath>
#include <limits>

#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/render/ray_cast.hpp"

namespace mmmsim::render {
namespace {

/// Is `body` the point's body, an ancestor up to two levels, or a child of it?
bool nearBody(const mjModel* m, int point_body, int body) {
  if (body == point_body) return true;
  int b = point_body;
  for (int up = 0; up < 2 && b > 0; ++up) {
    b = m->body_parentid[b];
    if (body == b && b > 0) return true;
  }
  return body > 0 && m->body_parentid[body] == point_body;
}

/// Surfaces closer than this to a camera belong to the head the camera sits in (ARMAR-III's eye
/// cameras are inside its head's collision box; the renderer culls those back faces).
constexpr double kOwnHeadRadius_m = 0.15;

bool sees(const StereoScene& scene, const PinholeCamera& cam, const mjData* d, const Eigen::Vector3d& p_world,
          int point_body, const Eigen::Vector2d& uv) {
  if (!std::isfinite(uv.x()) || !cam.inImage(uv)) return false;
  const mjModel* m = scene.model.get();
  const Eigen::Vector3d ray = p_world - cam.p_world_cam_m;  // |ray| = distance to the point
  const double distance = ray.norm();
  mjtByte groups[mjNGROUP] = {0};
  for (int g : kSceneGroups) groups[g] = 1;
  double travelled = 0;  // in units of |ray|
  for (int hop = 0; hop < 8; ++hop) {
    const Eigen::Vector3d from = cam.p_world_cam_m + travelled * ray;
    int geom = -1;
    const mjtNum t = castRay(m, d, from.data(), ray.data(), groups, 1, -1, &geom);
    if (t < 0 || geom < 0 || travelled + t >= 1.0) return true;  // nothing before the point
    if ((travelled + t) * distance < kOwnHeadRadius_m) {
      travelled += t + 1e-6;  // skip the camera's own head and look further
      continue;
    }
    return nearBody(m, point_body, m->geom_bodyid[geom]);
  }
  return false;
}

void appendNumber(std::string& s, double v) {
  s += ',';
  s += formatNumber(v == 0.0 ? 0.0 : v);
}

}  // namespace

FrameGroundTruth computeGroundTruth(const StereoScene& scene, const StereoCalibration& calibration, const mjData* d) {
  FrameGroundTruth gt;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int p = 0; p < kGtPointCount; ++p) {
    GtPointSample& s = gt[static_cast<size_t>(p)];
    s.p_world_m = scene.pointWorld(d, p);
    s.p_left_m = calibration.left.toCamera(s.p_world_m);
    s.uv_left = calibration.left.projectWorld(s.p_world_m).value_or(Eigen::Vector2d(nan, nan));
    s.uv_right = calibration.right.projectWorld(s.p_world_m).value_or(Eigen::Vector2d(nan, nan));
    const int body = scene.points[static_cast<size_t>(p)].body;
    s.visible_left = sees(scene, calibration.left, d, s.p_world_m, body, s.uv_left);
    s.visible_right = sees(scene, calibration.right, d, s.p_world_m, body, s.uv_right);
  }
  return gt;
}

std::string groundTruthCsvHeader() {
  return "frame,time_ms,point,x_world_mm,y_world_mm,z_world_mm,x_left_mm,y_left_mm,z_left_mm,"
         "u_left,v_left,u_right,v_right,visible_left,visible_right\n";
}

std::string groundTruthCsvRows(int frame, double time_ms, const FrameGroundTruth& gt) {
  std::string out;
  for (int p = 0; p < kGtPointCount; ++p) {
    const GtPointSample& s = gt[static_cast<size_t>(p)];
    out += std::to_string(frame);
    appendNumber(out, time_ms);
    out += ',';
    out += gtPointName(p);
    for (int i = 0; i < 3; ++i) appendNumber(out, 1000.0 * s.p_world_m[i]);
    for (int i = 0; i < 3; ++i) appendNumber(out, 1000.0 * s.p_left_m[i]);
    for (double v : {s.uv_left.x(), s.uv_left.y(), s.uv_right.x(), s.uv_right.y()}) {
      if (std::isfinite(v)) appendNumber(out, v);
      else out += ",nan";
    }
    out += s.visible_left ? ",1" : ",0";
    out += s.visible_right ? ",1\n" : ",0\n";
  }
  return out;
}

}  // namespace mmmsim::render

#include "mmmsim/validate/worst_frame.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "mmmsim/validate/report.hpp"

#ifdef MMMSIM_HAVE_RENDER
#include <opencv2/core.hpp>

#include "mmmsim/render/async_png_writer.hpp"
#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#endif

namespace mmmsim::validate {

const Violation* violationToPicture(const CheckResult& result) {
  const Violation* best = nullptr;
  for (const Violation& v : result.violations)
    if (v.code == ReasonCode::SelfCollision && (!best || v.excess > best->excess)) best = &v;
  if (best) return best;
  for (const Violation* v : worstViolations(result, result.violations.size()))
    if (v->joint >= 0 && v->code != ReasonCode::NonFinite) return v;
  return nullptr;
}

#ifndef MMMSIM_HAVE_RENDER

bool worstFrameRenderingBuilt() { return false; }

WorstFramePicture renderWorstFrame(const CheckResult&, const CheckInput&, int, int) {
  return {std::nullopt, "this build of mmmsim has no offscreen renderer (mmmsim_render)"};
}

#else

bool worstFrameRenderingBuilt() { return true; }

namespace {

/// Geoms of `body` and of every body below it.
void geomsBelow(const mjModel& m, int body, std::set<int>& out) {
  for (int g = 0; g < m.ngeom; ++g) {
    for (int b = m.geom_bodyid[g]; b > 0; b = m.body_parentid[b])
      if (b == body) {
        out.insert(g);
        break;
      }
  }
}

}  // namespace

WorstFramePicture renderWorstFrame(const CheckResult& result, const CheckInput& in, int width, int height) {
  const Violation* v = violationToPicture(result);
  if (!v) return {std::nullopt, result.pass ? "the check passed: no frame to show" : "no finding has a pose to show"};
  const Trajectory& t = *in.trajectory;
  const mjModel& model = *in.model;
  const int k = std::clamp(v->frame_worst, 0, t.frameCount() - 1);
  const int k1 = std::min(k + 1, t.frameCount() - 1);
  Eigen::VectorXd q = t.q.row(k).transpose();
  if (v->worst_fraction > 0) q += v->worst_fraction * (t.q.row(k1).transpose() - q);
  if (!q.allFinite()) return {std::nullopt, "the worst frame has non-finite values"};

  std::set<int> hot;
  std::string what;
  if (v->geom_a >= 0) {
    hot = {v->geom_a, v->geom_b};
    what = fmt::format("{} / {}: distance {:.1f} mm", geomName(model, v->geom_a), geomName(model, v->geom_b), v->value);
  } else {
    geomsBelow(model, model.jnt_bodyid[t.joints[v->joint].joint_id], hot);
    what = fmt::format("{} {}: {:.4g} {} (limit {:.4g})", codeName(v->code), t.joints[v->joint].name, v->value, unitOf(*v, t), v->limit);
  }
  const std::string when = v->worst_fraction > 0 ? fmt::format("between frames {} and {} ({:.0f} %)", k, k1, 100 * v->worst_fraction)
                                                 : fmt::format("frame {}", k);
  try {
    auto gl = render::GlContext::create(render::GlBackend::Auto);
    mjModel* m = mj_copyModel(nullptr, &model);
    for (int g = 0; g < m->ngeom; ++g) {
      float* rgba = m->geom_rgba + 4 * g;
      if (hot.count(g)) {
        rgba[0] = 0.95f, rgba[1] = 0.1f, rgba[2] = 0.1f, rgba[3] = 1.0f;
      } else if (m->geom_group[g] == 0) {  // other collision geoms: pale and see-through
        rgba[0] = rgba[1] = rgba[2] = 0.8f;
        rgba[3] = 0.45f;
      }
    }
    mjData* d = mj_makeData(m);
    mju_copy(d->qpos, m->qpos0, m->nq);
    for (int j = 0; j < t.jointCount(); ++j) d->qpos[t.joints[j].qpos_adr] = q[j];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_camlight(m, d);
    Eigen::Vector3d centre = Eigen::Vector3d::Zero();
    for (int g : hot) centre += Eigen::Map<const Eigen::Vector3d>(d->geom_xpos + 3 * g);
    if (!hot.empty()) centre /= static_cast<double>(hot.size());
    render::RenderSettings settings;
    settings.width = width;
    settings.height = height;
    settings.offsamples = 4;
    std::vector<cv::Mat> views;
    {
      render::OffscreenRenderer renderer(m, settings);
      render::RenderedImages images;
      // MuJoCo looks along (cos az, sin az) in the ground plane: −90° looks along −y, i.e. from in
      // front of the robot (it faces +y); −130° from its front right.
      for (double azimuth : {-90.0, -130.0}) {
        mjvCamera cam;
        mjv_defaultCamera(&cam);
        cam.type = mjCAMERA_FREE;
        for (int i = 0; i < 3; ++i) cam.lookat[i] = centre[i];
        cam.distance = 2.4;
        cam.azimuth = azimuth;
        cam.elevation = -12;
        renderer.render(d, cam, render::RenderRequest{}, images);
        views.push_back(images.bgr.clone());
      }
    }
    mj_deleteData(d);
    mj_deleteModel(m);
    cv::Mat both;
    cv::hconcat(views, both);
    std::vector<unsigned char> png;
    render::encodePng(both, png);
    return {std::string(png.begin(), png.end()), what + " at " + when + " (red: the offending geoms; left: front view, right: three-quarter view)"};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("rendering failed: ") + e.what()};
  }
}

#endif

}  // namespace mmmsim::validate

// Offscreen renderer on a small hand-written MJCF: image orientation (row 0 = top), pinhole
// intrinsics (sphere centroids land where K puts them), metric depth against mj_ray, and
// segmentation ids = mjModel geom ids. Runs under Xvfb (GLFW) or with EGL.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/render/pinhole.hpp"
#include "mmmsim/render/ray_cast.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim::render;

namespace {

// Camera at the origin looking along +y (up = +z); a red sphere 2 m ahead, a green box high up,
// a blue capsule low and to the right, and a grey back wall at 3 m (a box, not a plane).
const char* kModel = R"(<mujoco model="render_test">
  <visual><quality offsamples="0"/></visual>
  <worldbody>
    <light directional="true" dir="0 1 -1"/>
    <camera name="cam" pos="0 0 1" xyaxes="1 0 0 0 0 1" fovy="45"/>
    <geom name="sphere" type="sphere" pos="0.15 2 1.05" size="0.1" rgba="1 0 0 1"/>
    <geom name="top_box" type="box" pos="0 2 1.7" size="0.3 0.05 0.05" rgba="0 1 0 1"/>
    <geom name="capsule" type="capsule" fromto="0.4 1.8 0.5 0.6 2.2 0.6" size="0.06" rgba="0 0 1 1"/>
    <geom name="wall" type="box" pos="0 3.05 1" size="3 0.05 3" rgba="0.5 0.5 0.5 1"/>
  </worldbody>
</mujoco>)";

struct Fixture {
  std::unique_ptr<GlContext> gl = GlContext::create();
  mmmsim::sim::ModelCopy copy{mmmsim::sim::Model::fromMjcf(kModel, "t.xml")};
  mjModel* m = copy.model();
  mjData* d = copy.data();
  Fixture() { mj_forward(m, d); }
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

TEST(RenderOffscreen, SizesAndTopDownRows) {
  Fixture& f = fixture();
  RenderSettings settings;
  settings.width = 320;
  settings.height = 240;
  OffscreenRenderer renderer(f.m, settings);
  RenderedImages images;
  renderer.render(f.d, 0, {true, true, true}, images);
  ASSERT_EQ(images.bgr.rows, 240);
  ASSERT_EQ(images.bgr.cols, 320);
  ASSERT_EQ(images.bgr.type(), CV_8UC3);
  ASSERT_EQ(images.depth_m.type(), CV_32FC1);
  ASSERT_EQ(images.geom_id.type(), CV_32SC1);
  // The green box is above the camera (z = 1.7 m vs 1 m): it must be in the upper rows.
  const int box = mj_name2id(f.m, mjOBJ_GEOM, "top_box");
  int top_rows = 0, bottom_rows = 0;
  for (int v = 0; v < 240; ++v)
    for (int u = 0; u < 320; ++u)
      if (images.geom_id.at<int>(v, u) == box) (v < 120 ? top_rows : bottom_rows)++;
  EXPECT_GT(top_rows, 100);
  EXPECT_EQ(bottom_rows, 0);
  // Colours are BGR: the box is green, the sphere red (channel 2).
  const cv::Mat box_mask = images.geom_id == box;
  const cv::Mat sphere_mask = images.geom_id == mj_name2id(f.m, mjOBJ_GEOM, "sphere");
  const cv::Scalar box_colour = cv::mean(images.bgr, box_mask), sphere_colour = cv::mean(images.bgr, sphere_mask);
  EXPECT_GT(box_colour[1], 2 * box_colour[0]);
  EXPECT_GT(box_colour[1], 2 * box_colour[2]);
  EXPECT_GT(sphere_colour[2], 2 * sphere_colour[1]);
}

TEST(RenderOffscreen, SphereCentroidMatchesIntrinsics) {
  Fixture& f = fixture();
  for (const auto& [w, h] : {std::pair{640, 480}, std::pair{320, 240}, std::pair{500, 500}}) {
    RenderSettings settings;
    settings.width = w;
    settings.height = h;
    OffscreenRenderer renderer(f.m, settings);
    RenderedImages images;
    renderer.render(f.d, 0, {false, false, true}, images);
    const PinholeCamera cam = pinholeFromMujoco(f.m, f.d, 0, w, h);
    EXPECT_DOUBLE_EQ(cam.K(0, 2), w / 2.0 - 0.5);
    EXPECT_DOUBLE_EQ(cam.K(0, 0), (h / 2.0) / std::tan(45.0 * M_PI / 360.0));
    const int sphere = mj_name2id(f.m, mjOBJ_GEOM, "sphere");
    double su = 0, sv = 0, n = 0;
    for (int v = 0; v < h; ++v)
      for (int u = 0; u < w; ++u)
        if (images.geom_id.at<int>(v, u) == sphere) su += u, sv += v, n += 1;
    ASSERT_GT(n, 50);
    // The silhouette of a sphere is an ellipse centred at c_xy·c_z / (c_z² − r²) (normalised).
    const Eigen::Vector3d c = cam.toCamera(Eigen::Vector3d(0.15, 2, 1.05));
    const double r = 0.1, s = c.z() / (c.z() * c.z() - r * r);
    const Eigen::Vector3d centre = cam.K * Eigen::Vector3d(c.x() * s, c.y() * s, 1.0);
    EXPECT_NEAR(su / n, centre.x(), 0.2) << w << "x" << h;
    EXPECT_NEAR(sv / n, centre.y(), 0.2) << w << "x" << h;
    // The sphere is right of and above the optical axis: u > cx, v < cy.
    EXPECT_GT(su / n, cam.K(0, 2));
    EXPECT_LT(sv / n, cam.K(1, 2));
  }
}

TEST(RenderOffscreen, DepthAgreesWithRayCast) {
  Fixture& f = fixture();
  OffscreenRenderer renderer(f.m, {});
  RenderedImages images;
  renderer.render(f.d, 0, {false, true, true}, images);
  const PinholeCamera cam = pinholeFromMujoco(f.m, f.d, 0, 640, 480);
  // z-depth of the true (analytic) surface through a pixel; ray direction has camera z = 1.
  auto trueDepth = [&](double u, double v, int* geom) {
    const Eigen::Vector3d ray_world = cam.R_world_cam * cam.rayCamera(u, v);
    return castRay(f.m, f.d, cam.p_world_cam_m.data(), ray_world.data(), nullptr, 1, -1, geom);
  };
  double worst = 0;
  int compared = 0, grazing = 0;
  for (int v = 2; v < 480; v += 6)
    for (int u = 2; u < 640; u += 6) {
      int geom = -1;
      const double t = trueDepth(u, v, &geom);
      const float z = images.depth_m.at<float>(v, u);
      if (t < 0) {
        EXPECT_EQ(z, 0.0f);
        continue;
      }
      if (geom != images.geom_id.at<int>(v, u)) continue;  // silhouette pixel of a tessellated shape
      // Surface slope from neighbouring rays: tan(incidence) = |dz| / (z/f · du). Beyond 60° the
      // renderer's flat facets (inside the true surface) are off by the facet sag / cos(incidence).
      int g1, g2, g3, g4;
      const double du = trueDepth(u + 1, v, &g1) - trueDepth(u - 1, v, &g2);
      const double dv = trueDepth(u, v + 1, &g3) - trueDepth(u, v - 1, &g4);
      const double footprint = 2.0 * t / cam.K(0, 0);
      if (g1 != geom || g2 != geom || g3 != geom || g4 != geom ||
          std::hypot(du, dv) / footprint > std::tan(60.0 * M_PI / 180.0)) {
        ++grazing;
        continue;
      }
      worst = std::max(worst, std::abs(t - z));
      ++compared;
    }
  EXPECT_GT(compared, 7000);
  EXPECT_LT(grazing, compared / 10);
  EXPECT_LT(worst, 0.002) << "worst |depth − ray| over " << compared << " pixels (" << grazing << " grazing skipped)";
}

TEST(RenderOffscreen, SegmentationIdsAreModelGeomIds) {
  Fixture& f = fixture();
  OffscreenRenderer renderer(f.m, {});
  RenderedImages images;
  renderer.render(f.d, 0, {false, false, true}, images);
  std::vector<int> counts(static_cast<size_t>(f.m->ngeom), 0);
  for (int v = 0; v < 480; ++v)
    for (int u = 0; u < 640; ++u) {
      const int id = images.geom_id.at<int>(v, u);
      ASSERT_GE(id, -1);
      ASSERT_LT(id, f.m->ngeom);
      if (id >= 0) ++counts[static_cast<size_t>(id)];
    }
  for (int g = 0; g < f.m->ngeom; ++g) EXPECT_GT(counts[static_cast<size_t>(g)], 100) << mj_id2name(f.m, mjOBJ_GEOM, g);
  // The wall fills the background: its pixels dominate.
  EXPECT_GT(counts[static_cast<size_t>(mj_name2id(f.m, mjOBJ_GEOM, "wall"))], 200000);
}

TEST(RenderOffscreen, HiddenGroupsAreNotDrawn) {
  Fixture& f = fixture();
  RenderSettings settings;
  settings.geom_groups = {3};  // every geom of the model is in group 0
  OffscreenRenderer renderer(f.m, settings);
  RenderedImages images;
  renderer.render(f.d, 0, {false, true, true}, images);
  EXPECT_EQ(cv::countNonZero(images.geom_id != -1), 0);
  EXPECT_EQ(cv::countNonZero(images.depth_m), 0);
}

TEST(RenderOffscreen, BackendNames) {
  EXPECT_EQ(parseGlBackend("egl"), GlBackend::Egl);
  EXPECT_EQ(parseGlBackend("glfw"), GlBackend::Glfw);
  EXPECT_EQ(toString(GlBackend::Auto), "auto");
  EXPECT_THROW(parseGlBackend("osmesa"), std::exception);
  EXPECT_NE(resolveGlBackend(GlBackend::Auto), GlBackend::Auto);
}

TEST(RenderOffscreen, ABadSizeThrowsAndFreesWhatWasMade) {
  // Thrown after the model copy, the scene and the context were made (run under ASan: no leak).
  Fixture& f = fixture();
  RenderSettings huge;
  huge.width = 1 << 20;  // beyond any GL_MAX_RENDERBUFFER_SIZE
  huge.height = 8;
  EXPECT_THROW(OffscreenRenderer(f.m, huge), std::runtime_error);
  RenderSettings empty;
  empty.width = 0;
  EXPECT_THROW(OffscreenRenderer(f.m, empty), std::invalid_argument);
  // The GL context is still usable.
  OffscreenRenderer renderer(f.m, {});
  RenderedImages images;
  renderer.render(f.d, 0, {true, false, false}, images);
  EXPECT_EQ(images.bgr.cols, 640);
}

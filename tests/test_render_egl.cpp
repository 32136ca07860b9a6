// The EGL surfaceless back end renders without any X server (DISPLAY removed from the
// environment): colour, depth and segmentation of a small scene.
#include <gtest/gtest.h>

#include <cstdlib>
#include <cstring>
#include <memory>
#include <opencv2/imgproc.hpp>

#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/render/pinhole.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim::render;

TEST(RenderEgl, RendersWithoutDisplay) {
  unsetenv("DISPLAY");
  unsetenv("MMMSIM_GL");
  ASSERT_EQ(resolveGlBackend(GlBackend::Auto), GlBackend::Egl);
  std::unique_ptr<GlContext> gl;
  try {
    gl = GlContext::create(GlBackend::Auto);
  } catch (const std::exception& e) {
    FAIL() << "EGL surfaceless context: " << e.what();
  }
  EXPECT_EQ(gl->backend(), GlBackend::Egl);
  EXPECT_EQ(gl->window(), nullptr);

  const char* xml = R"(<mujoco><worldbody>
      <camera name="c" pos="0 0 0" xyaxes="1 0 0 0 0 1" fovy="60"/>
      <geom name="ball" type="sphere" pos="0 2 0" size="0.25" rgba="0.9 0.6 0.4 1"/>
    </worldbody></mujoco>)";
  mmmsim::sim::ModelCopy copy{mmmsim::sim::Model::fromMjcf(xml, "e.xml")};
  mjModel* m = copy.model();
  mjData* d = copy.data();
  mj_forward(m, d);
  {
    RenderSettings settings;
    settings.width = 200;
    settings.height = 150;
    OffscreenRenderer renderer(m, settings);
    RenderedImages images;
    renderer.render(d, 0, {true, true, true}, images);
    // The ball is centred on the optical axis: the central pixel is the ball, 1.75 m away.
    EXPECT_EQ(images.geom_id.at<int>(75, 100), 0);
    EXPECT_NEAR(images.depth_m.at<float>(75, 100), 1.75, 0.002);
    EXPECT_EQ(images.geom_id.at<int>(0, 0), -1);
    EXPECT_EQ(images.depth_m.at<float>(0, 0), 0.0f);
    const cv::Vec3b px = images.bgr.at<cv::Vec3b>(75, 100);
    EXPECT_GT(px[2], px[0]);  // reddish (BGR)
    const cv::Moments mo = cv::moments(images.geom_id == 0, true);
    const PinholeCamera cam = pinholeFromMujoco(m, d, 0, 200, 150);
    EXPECT_NEAR(mo.m10 / mo.m00, cam.K(0, 2), 0.1);
    EXPECT_NEAR(mo.m01 / mo.m00, cam.K(1, 2), 0.1);
  }
}

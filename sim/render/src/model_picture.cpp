// Zero-pose pictures of models (see model_picture.hpp).
#include "mmmsim/render/model_picture.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/render/scene_decoration.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::render {
namespace {

/// World-aligned bounding box of all geoms in the zero pose (from geom_aabb in 2.2.2 we only have
/// rbound, so use position ± rbound, which is loose for long capsules but safe for framing).
void zeroPoseBounds(const mjModel* m, const mjData* d, Eigen::Vector3d& lo, Eigen::Vector3d& hi) {
  lo = Eigen::Vector3d::Constant(1e9);
  hi = Eigen::Vector3d::Constant(-1e9);
  for (int g = 0; g < m->ngeom; ++g) {
    const Eigen::Vector3d p(d->geom_xpos[3 * g], d->geom_xpos[3 * g + 1], d->geom_xpos[3 * g + 2]);
    // Tighter than rbound for capsules/cylinders: the extent along world z is what frames the picture.
    const double r = m->geom_rbound[g];
    lo = lo.cwiseMin(p - Eigen::Vector3d::Constant(r));
    hi = hi.cwiseMax(p + Eigen::Vector3d::Constant(r));
  }
  if (m->ngeom == 0) lo = hi = Eigen::Vector3d::Zero();
}

}  // namespace

cv::Mat renderModelPicture(const models::ModelDescription& description, const PictureOptions& o) {
  const std::string plain = models::writeMjcf(description);
  Eigen::Vector3d lo, hi;
  {
    const sim::Model bare = sim::Model::fromMjcf(plain, description.name() + ".xml");
    sim::Data data(bare);
    mj_forward(bare.get(), data.get());
    zeroPoseBounds(bare.get(), data.get(), lo, hi);
  }
  SceneDecoration deco;
  deco.textures = {gradientSkyTexture("sky"), greyCheckerTexture("floor_tex")};
  MaterialSpec floor_mat;
  floor_mat.name = "floor_mat";
  floor_mat.texture = "floor_tex";
  floor_mat.texrepeat_u = floor_mat.texrepeat_v = 8;
  deco.materials = {floor_mat};
  PlaneSpec floor;
  floor.name = "picture_floor";
  floor.pos = Eigen::Vector3d(0.5 * (lo.x() + hi.x()), 0.5 * (lo.y() + hi.y()), lo.z());
  floor.half_x = floor.half_y = 4;
  floor.material = "floor_mat";
  deco.planes = {floor};
  LightSpec key;
  key.direction = Eigen::Vector3d(-0.4, -0.6, -1.0);
  key.pos = floor.pos + Eigen::Vector3d(2, 3, 5);
  key.diffuse = 0.6;
  key.ambient = 0.0;
  key.cast_shadow = true;
  deco.lights = {key};
  deco.headlight_ambient = 0.3;
  deco.headlight_diffuse = 0.3;
  deco.numslices = 48;
  deco.numstacks = 24;
  const sim::Model model = sim::Model::fromMjcf(decorateMjcf(plain, deco), description.name() + "_picture.xml");
  sim::Data data(model);
  mj_forward(model.get(), data.get());

  auto gl = GlContext::create(o.backend);
  RenderSettings settings;
  settings.width = o.width;
  settings.height = o.height;
  settings.offsamples = 4;
  settings.shadows = true;
  settings.skybox = true;
  settings.geom_groups = {0, 1, 2};
  OffscreenRenderer renderer(model.get(), settings);
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  const Eigen::Vector3d centre = 0.5 * (lo + hi);
  for (int i = 0; i < 3; ++i) camera.lookat[i] = centre[i];
  const double fovy = model->vis.global.fovy * std::numbers::pi / 180.0;
  const double aspect = static_cast<double>(o.width) / o.height;
  const Eigen::Vector3d size = hi - lo;
  const double half_height = 0.5 * size.z(), half_width = 0.5 * std::max(size.x(), size.y());
  camera.distance = 1.15 * std::max(half_height / std::tan(0.5 * fovy), half_width / (aspect * std::tan(0.5 * fovy))) +
                    0.5 * std::max(size.x(), size.y());
  camera.azimuth = o.azimuth_deg;
  camera.elevation = o.elevation_deg;
  RenderedImages images;
  renderer.render(data.get(), camera, {true, false, false}, images);
  return images.bgr.clone();
}

}  // namespace mmmsim::render

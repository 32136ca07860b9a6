// MMM + robot side by side with collisions highlighted (see motion_view.hpp).
#include "mmmsim/render/motion_view.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>

#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/render/scene_decoration.hpp"

namespace mmmsim::render {
namespace {

/// The MMM display model: the description plus a floor and a light.
std::string humanDisplayMjcf(const models::ModelDescription& mmm) {
  SceneDecoration deco;
  const TextureSpec floor_tex = greyCheckerTexture("view_floor_tex");
  MaterialSpec floor_mat;
  floor_mat.name = "view_floor_mat";
  floor_mat.texture = floor_tex.name;
  floor_mat.texrepeat_u = floor_mat.texrepeat_v = 10;
  deco.textures = {floor_tex, gradientSkyTexture("view_sky")};
  deco.materials = {floor_mat};
  PlaneSpec floor;
  floor.name = "view_floor";
  floor.half_x = floor.half_y = 10;
  floor.material = floor_mat.name;
  deco.planes = {floor};
  LightSpec light;
  light.direction = Eigen::Vector3d(-0.3, -0.5, -1.0);
  light.pos = Eigen::Vector3d(1, 3, 5);
  light.diffuse = 0.5;
  light.ambient = 0.0;
  deco.lights = {light};
  deco.headlight_ambient = 0.3;
  deco.headlight_diffuse = 0.35;
  return decorateMjcf(models::writeMjcf(mmm), deco);
}

}  // namespace

MotionView::Part::Part(sim::Model m, Motion motion_)
    : model(std::move(m)), data(model), map(std::make_unique<sim::QposMap>(motion_.layout, model)), motion(std::move(motion_)) {
  geom_hit.assign(static_cast<size_t>(model->ngeom), 0);
}

void MotionView::Part::pose(int f, double collision_depth_m) {
  const mjModel* m = model.get();
  mjData* d = data.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0;
  map->toQpos(motion.frames.row(f).data(), d->qpos);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
  mj_collision(m, d);
  std::fill(geom_hit.begin(), geom_hit.end(), 0);
  std::set<std::pair<std::string, std::string>> seen;
  pairs.clear();
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.dist > -collision_depth_m) continue;
    geom_hit[static_cast<size_t>(con.geom1)] = geom_hit[static_cast<size_t>(con.geom2)] = 1;
    const char* b1 = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[con.geom1]);
    const char* b2 = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[con.geom2]);
    std::pair<std::string, std::string> p(b1 ? b1 : "?", b2 ? b2 : "?");
    if (p.first > p.second) std::swap(p.first, p.second);
    if (seen.insert(p).second) pairs.push_back(p);
  }
}

namespace {
std::optional<ViewRobot> compiled(std::optional<std::pair<models::ModelDescription, Motion>> robot) {
  if (!robot) return std::nullopt;
  return ViewRobot{sim::Model::fromDescription(robot->first), std::move(robot->second), Eigen::Matrix3d::Identity()};
}
}  // namespace

MotionView::MotionView(const models::ModelDescription& mmm_model, Motion mmm,
                       std::optional<std::pair<models::ModelDescription, Motion>> robot, const MotionViewOptions& options)
    : MotionView(mmm_model, std::move(mmm), compiled(std::move(robot)), options) {}

MotionView::MotionView(const models::ModelDescription& mmm_model, Motion mmm, std::optional<ViewRobot> robot, const MotionViewOptions& options)
    : options_(options),
      mmm_(mmm),
      human_(sim::Model::fromMjcf(humanDisplayMjcf(mmm_model), mmm_model.name() + "_view.xml"), std::move(mmm)) {
  if (mmm_.frameCount() == 0) throw std::invalid_argument("the motion has no frames");
  if (robot) {
    if (robot->motion.frameCount() != mmm_.frameCount())
      throw std::invalid_argument("robot motion and MMM motion differ in frame count");
    R_mmm_robot_ = robot->R_mmm_robot;
    robot_ = std::make_unique<Part>(std::move(robot->model), std::move(robot->motion));
  }
  setFrame(0);
  // Heading and right side of the MMM at frame 0 from its root body's axes (y = forward, x = right).
  const mjData* d = human_.data.get();
  const int root = 1;
  const Eigen::Vector2d forward(d->xmat[9 * root + 1], d->xmat[9 * root + 4]);
  if (forward.norm() > 1e-6) heading_ = forward.normalized();
  const Eigen::Vector2d right(heading_.y(), -heading_.x());
  robot_shift_m_ = Eigen::Vector3d(right.x(), right.y(), 0) * options_.robot_offset_m;
}

void MotionView::setFrame(int f) {
  f = std::clamp(f, 0, frameCount() - 1);
  if (f == frame_) return;
  frame_ = f;
  human_.pose(f, options_.collision_depth_m);
  if (robot_) robot_->pose(f, options_.collision_depth_m);
}

void MotionView::fillScene(const mjvOption& option, mjvCamera& camera, mjvScene& scene) {
  mjvPerturb perturb;
  mjv_defaultPerturb(&perturb);
  mjv_updateScene(human_.model.get(), human_.data.get(), &option, &perturb, &camera, mjCAT_ALL, &scene);
  const float red[4] = {0.95f, 0.1f, 0.1f, 1.0f};
  auto highlight = [&](int from, const Part& part) {
    if (!options_.highlight_collisions) return;
    for (int i = from; i < scene.ngeom; ++i) {
      mjvGeom& g = scene.geoms[i];
      if (g.objtype == mjOBJ_GEOM && g.objid >= 0 && part.geom_hit[static_cast<size_t>(g.objid)])
        std::copy(red, red + 4, g.rgba);
    }
  };
  highlight(0, human_);
  if (!robot_) return;
  const int first = scene.ngeom;
  // Not the robot's static geoms: a floor of its own would lie in the MMM's (turned and shifted).
  mjv_addGeoms(robot_->model.get(), robot_->data.get(), &option, &perturb, mjCAT_DYNAMIC | mjCAT_DECOR, &scene);
  for (int i = first; i < scene.ngeom; ++i) {
    mjvGeom& g = scene.geoms[i];
    const Eigen::Vector3d p = R_mmm_robot_ * Eigen::Vector3d(g.pos[0], g.pos[1], g.pos[2]) + robot_shift_m_;
    const Eigen::Matrix3d R = R_mmm_robot_ * Eigen::Map<const Eigen::Matrix<float, 3, 3, Eigen::RowMajor>>(g.mat).cast<double>();
    for (int k = 0; k < 3; ++k) g.pos[k] = static_cast<float>(p[k]);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) g.mat[3 * r + c] = static_cast<float>(R(r, c));
  }
  highlight(first, *robot_);
}

void MotionView::frameCamera(mjvCamera& camera) const {
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FREE;
  const mjData* d = human_.data.get();
  const int root = 1;  // the MMM's root body
  const Eigen::Vector3d centre = Eigen::Vector3d(d->xpos[3 * root], d->xpos[3 * root + 1], 0.9) + 0.5 * robot_shift_m_;
  for (int i = 0; i < 3; ++i) camera.lookat[i] = centre[i];
  camera.distance = robot_ ? 4.2 : 3.2;
  // Looking at the MMM's front: the camera looks along −heading.
  camera.azimuth = std::atan2(-heading_.y(), -heading_.x()) * 180.0 / 3.14159265358979323846;
  camera.elevation = -10;
}

std::string MotionView::statusLine() const {
  return fmt::format("frame {}/{}  t {:.3f} s", frame_ + 1, frameCount(), (timeMs(frame_) - timeMs(0)) / 1000.0);
}

std::string MotionView::collisionText() const {
  auto list = [](const std::vector<std::pair<std::string, std::string>>& pairs) {
    if (pairs.empty()) return std::string("none");
    std::string s;
    for (size_t i = 0; i < pairs.size() && i < 4; ++i) {
      if (i) s += ", ";
      s += pairs[i].first;
      s += '-';
      s += pairs[i].second;
    }
    if (pairs.size() > 4) s += fmt::format(" (+{})", pairs.size() - 4);
    return s;
  };
  std::string text = "MMM collisions: ";
  text += list(human_.pairs);
  if (robot_) {
    text += "\nrobot collisions: ";
    text += list(robot_->pairs);
  }
  return text;
}

}  // namespace mmmsim::render

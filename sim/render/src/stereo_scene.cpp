// The stereo scene: MMM human + ARMAR-III (or a free rig) in one model (see stereo_scene.hpp).
#include "mmmsim/render/stereo_scene.hpp"

#include <numbers>
#include <set>

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/render/scene_decoration.hpp"

namespace mmmsim::render {
namespace {

using Eigen::Vector3d;
using Eigen::Vector4d;

constexpr const char* kPointNames[kGtPointCount] = {"head",       "left_shoulder", "right_shoulder",
                                                    "left_elbow", "right_elbow",   "left_wrist",
                                                    "right_wrist", "left_hand",    "right_hand"};
/// The MMM site of each point. The head point is added here: the centre of the head as the
/// tracker's HMC model has it (its score_Head: 0.065 H above the skull base, 0.01 H forward).
constexpr const char* kPointSites[kGtPointCount] = {"gt_head",  "score_LS", "score_RS", "score_LE",   "score_RE",
                                                    "score_LW", "score_RW", "score_LHand", "score_RHand"};
constexpr const char* kLeftCameraArmar = "EyeLeftCamera";
constexpr const char* kRightCameraArmar = "EyeRightCamera";

Vector4d opaque(const Vector3d& rgb) { return {rgb.x(), rgb.y(), rgb.z(), 1.0}; }

models::GeomDesc visualSphere(const std::string& name, const Vector3d& pos, double r, const Vector4d& rgba) {
  models::GeomDesc g;
  g.name = name;
  g.type = models::GeomType::Sphere;
  g.role = models::GeomRole::Visual;
  g.size = Vector3d(r, 0, 0);
  g.pos = pos;
  g.rgba = rgba;
  return g;
}

models::GeomDesc visualCapsule(const std::string& name, const Vector3d& from, const Vector3d& to, double r,
                               const Vector4d& rgba) {
  models::GeomDesc g;
  g.name = name;
  g.type = models::GeomType::Capsule;
  g.role = models::GeomRole::Visual;
  g.size = Vector3d(r, 0, 0);
  g.fromto = std::array<Vector3d, 2>{from, to};
  g.rgba = rgba;
  return g;
}

/// Colours the MMM's capsules by the body they belong to (skin, shirt, trousers, shoes) and adds
/// visual-only flesh (group 1, never colliding) where the collision capsules leave gaps: spheres
/// at shoulders, elbows, wrists, hips, knees and ankles, the hand up to the wrist and rounder
/// torso and pelvis volumes. Sizes are fractions of the body height H.
/// Returns the names of the shirt's geoms (for the shirt texture).
std::vector<std::string> dressHuman(std::vector<models::BodyDesc>& bodies, const Appearance& a, double H) {
  std::vector<std::string> shirt_geoms;
  const std::set<std::string> skin = a.short_sleeves ? std::set<std::string>{"BUN", "BLN", "LW", "RW", "LE", "RE"}
                                                     : std::set<std::string>{"BUN", "BLN", "LW", "RW"};
  const std::set<std::string> shirt = {"BP", "BT", "LSC", "RSC", "LS", "RS", "LE", "RE"};
  const std::set<std::string> trousers = {"root", "LH", "RH", "LK", "RK"};
  const std::set<std::string> shoes = {"LA", "RA"};
  for (models::BodyDesc& b : bodies) {
    Vector4d rgba;
    if (skin.count(b.name)) rgba = opaque(a.skin_rgb);
    else if (shirt.count(b.name)) rgba = opaque(a.shirt_rgb);
    else if (trousers.count(b.name)) rgba = opaque(a.trousers_rgb);
    else if (shoes.count(b.name)) rgba = opaque(a.shoes_rgb);
    else continue;
    for (models::GeomDesc& g : b.geoms) g.rgba = rgba;
    const bool is_shirt = shirt.count(b.name) && !skin.count(b.name);
    const std::string& n = b.name;
    if (n == "LS" || n == "RS") b.geoms.push_back(visualSphere(n + "_flesh", Vector3d::Zero(), 0.026 * H, rgba));
    if (n == "LE" || n == "RE") b.geoms.push_back(visualSphere(n + "_flesh", Vector3d::Zero(), 0.020 * H, rgba));
    if (n == "LW" || n == "RW") {
      b.geoms.push_back(visualSphere(n + "_flesh", Vector3d::Zero(), 0.016 * H, rgba));
      b.geoms.push_back(visualCapsule(n + "_palm", Vector3d(0, 0.004, -0.005) * H, Vector3d(0, 0.004, -0.035) * H, 0.017 * H, rgba));
    }
    if (n == "LH" || n == "RH") b.geoms.push_back(visualSphere(n + "_flesh", Vector3d(0, 0, -0.02) * H, 0.040 * H, rgba));
    if (n == "LK" || n == "RK") b.geoms.push_back(visualSphere(n + "_flesh", Vector3d::Zero(), 0.031 * H, rgba));
    if (n == "LA" || n == "RA") b.geoms.push_back(visualSphere(n + "_flesh", Vector3d::Zero(), 0.022 * H, rgba));
    if (n == "BT") {
      models::GeomDesc torso = visualSphere("torso_flesh", Vector3d(0, 0, 0.105) * H, 0, rgba);
      torso.type = models::GeomType::Ellipsoid;
      torso.size = Vector3d(0.090, 0.060, 0.105) * H;
      b.geoms.push_back(torso);
    }
    if (n == "root") {
      models::GeomDesc pelvis = visualSphere("pelvis_flesh", Vector3d(0, 0, 0.030) * H, 0, rgba);
      pelvis.type = models::GeomType::Ellipsoid;
      pelvis.size = Vector3d(0.095, 0.062, 0.065) * H;
      b.geoms.push_back(pelvis);
    }
    if (is_shirt)
      for (const models::GeomDesc& g : b.geoms) shirt_geoms.push_back(g.name);
  }
  return shirt_geoms;
}

/// MuJoCo camera orientation (x right, y up, looking along −z) looking from `from` to `to`, up ≈ +z.
Eigen::Matrix3d lookAt(const Vector3d& from, const Vector3d& to) {
  const Vector3d forward = (to - from).normalized();
  Vector3d right = forward.cross(Vector3d::UnitZ());
  if (right.norm() < 1e-6) right = Vector3d::UnitX();
  right.normalize();
  const Vector3d up = right.cross(forward);
  Eigen::Matrix3d R;
  R.col(0) = right;
  R.col(1) = up;
  R.col(2) = -forward;
  return R;
}

void append(models::ModelSpec& into, const models::ModelDescription& part) {
  const int offset = static_cast<int>(into.bodies.size());
  for (models::BodyDesc b : part.bodies()) {
    if (b.parent >= 0) b.parent += offset;
    into.bodies.push_back(std::move(b));
  }
  into.excludes.insert(into.excludes.end(), part.excludes().begin(), part.excludes().end());
}

SceneDecoration decoration(const StereoScenario& s, const std::vector<std::string>& shirt_geoms) {
  SceneDecoration d;
  const SceneLook& look = s.scene;
  d.headlight_ambient = look.ambient;
  d.headlight_diffuse = look.headlight;
  d.headlight_specular = 0.05;
  // Finer than MuJoCo's 28 × 16 so that depth of the 18 cm torso stays within 1 mm of the true
  // surface up to 60° incidence.
  d.numslices = 48;
  d.numstacks = 24;
  TextureSpec floor_tex;
  floor_tex.name = "floor_tex";
  floor_tex.rgb1 = look.floor_rgb1;
  floor_tex.rgb2 = look.floor_rgb2;
  floor_tex.size_px = 512;
  d.textures.push_back(floor_tex);
  MaterialSpec floor_mat;
  floor_mat.name = "floor_mat";
  floor_mat.texture = "floor_tex";
  floor_mat.texrepeat_u = floor_mat.texrepeat_v = 10;
  d.materials.push_back(floor_mat);

  PlaneSpec floor;
  floor.name = "floor";
  floor.pos = Vector3d(s.subject.x_m, s.subject.y_m, 0);
  floor.half_x = floor.half_y = 8;
  floor.material = "floor_mat";
  d.planes.push_back(floor);
  if (look.backdrop_distance_m > 0) {
    // A wall behind the subject, facing the cameras (the world origin side).
    Vector3d towards_cameras = -Vector3d(s.subject.x_m, s.subject.y_m, 0);
    if (s.cameras.rig == CameraSetup::Rig::Armar3)
      towards_cameras = Vector3d(s.cameras.robot_x_m - s.subject.x_m, s.cameras.robot_y_m - s.subject.y_m, 0);
    else
      towards_cameras = Vector3d(s.cameras.position_m.x() - s.subject.x_m, s.cameras.position_m.y() - s.subject.y_m, 0);
    if (towards_cameras.norm() < 1e-6) towards_cameras = -Vector3d::UnitY();
    towards_cameras.normalize();
    PlaneSpec wall;
    wall.name = "backdrop";
    wall.normal = towards_cameras;
    wall.pos = Vector3d(s.subject.x_m, s.subject.y_m, 2.5) - look.backdrop_distance_m * towards_cameras;
    wall.half_x = 8;
    wall.half_y = 2.5;
    wall.rgba = opaque(look.background_rgb);
    d.planes.push_back(wall);
  }
  LightSpec sun;
  sun.direction = look.light_direction;
  sun.pos = Vector3d(s.subject.x_m, s.subject.y_m, 0) - 5.0 * look.light_direction.normalized();
  sun.ambient = 0;
  sun.diffuse = look.diffuse;
  sun.specular = 0.1;
  sun.cast_shadow = look.shadows;
  d.lights.push_back(sun);

  const Appearance& a = s.subject.appearance;
  if (a.shirt_texture != "none") {
    TextureSpec shirt;
    shirt.name = "shirt_tex";
    shirt.type = "cube";
    shirt.rgb1 = Vector3d(1, 1, 1);
    shirt.rgb2 = Vector3d(0.55, 0.55, 0.55);
    shirt.size_px = 64;
    if (a.shirt_texture == "speckle") {
      shirt.builtin = "flat";
      shirt.rgb2 = shirt.rgb1;
      shirt.mark = "random";
      shirt.random = 0.15;
      shirt.markrgb = Vector3d(0.5, 0.5, 0.5);
    }
    d.textures.push_back(shirt);
    MaterialSpec mat;
    mat.name = "shirt_mat";
    mat.texture = "shirt_tex";
    mat.texuniform = true;
    d.materials.push_back(mat);
    for (const std::string& g : shirt_geoms) d.geom_materials.emplace_back(g, "shirt_mat");
  }
  return d;
}

}  // namespace

const char* gtPointName(int point) { return kPointNames[point]; }

StereoScene buildStereoScene(const StereoScenario& s, const StereoSceneOptions& options) {
  models::MmmParams mmm_params;
  mmm_params.height_m = s.subject.height_m;
  mmm_params.mass_kg = s.subject.mass_kg;
  mmm_params.allowed_collisions = false;  // rendering computes no contacts
  const models::ModelDescription mmm = models::buildMmm(mmm_params);
  models::ModelSpec spec;
  spec.name = "stereo_" + s.name;
  spec.comment = "Stereo scene of scenario '" + s.name + "' (mmmsim render): the MMM human and " +
                 (s.cameras.rig == CameraSetup::Rig::Armar3 ? "ARMAR-III's eye cameras" : "a free stereo rig") + ".";
  append(spec, mmm);
  const int human_bodies = static_cast<int>(spec.bodies.size());
  const std::vector<std::string> shirt_geoms = dressHuman(spec.bodies, s.subject.appearance, s.subject.height_m);

  // The head point (a site in the skull body, as in the HMC model).
  for (models::BodyDesc& b : spec.bodies)
    if (b.name == "BUN") {
      models::SiteDesc head;
      head.name = kPointSites[0];
      head.pos = Vector3d(0, 0.01, 0.065) * s.subject.height_m;
      head.kind = models::SiteKind::Scoring;
      head.radius = 0.008;
      b.sites.push_back(head);
    }

  // Ground-truth marker spheres at the points (a visual geom in the point's body).
  std::vector<std::pair<std::string, int>> marker_groups;
  if (options.ground_truth_markers) {
    for (int p = 0; p < kGtPointCount; ++p) {
      models::GeomDesc g;
      g.name = std::string("gt_marker_") + kPointNames[p];
      g.type = models::GeomType::Sphere;
      g.role = models::GeomRole::Visual;
      g.size = Vector3d(options.marker_radius_m, 0, 0);
      g.rgba = Vector4d(1, 0, 1, 1);
      bool placed = false;
      for (models::BodyDesc& b : spec.bodies) {
        for (const models::SiteDesc& site : b.sites)
          if (site.name == kPointSites[p]) g.pos = site.pos, placed = true;
        if (placed) {
          b.geoms.push_back(g);
          break;
        }
      }
      if (!placed) throw std::logic_error(std::string("MMM model lacks the site of point ") + kPointNames[p]);
      marker_groups.emplace_back(g.name, kMarkerGroup);
    }
  }

  std::string left_name, right_name;
  if (s.cameras.rig == CameraSetup::Rig::Armar3) {
    models::Armar3Params params;
    params.fovy_deg = s.cameras.fovy_deg;
    params.image_width_px = s.cameras.width;
    params.image_height_px = s.cameras.height;
    params.allowed_collisions = false;  // rendering computes no contacts; sampling takes seconds
    const size_t first_robot = spec.bodies.size();
    append(spec, models::buildArmar3(params));
    const double yaw = s.cameras.robot_yaw_deg * std::numbers::pi / 180.0;
    const Eigen::Quaterniond q_yaw(Eigen::AngleAxisd(yaw, Vector3d::UnitZ()));
    for (size_t i = first_robot; i < spec.bodies.size(); ++i) {
      models::BodyDesc& b = spec.bodies[i];
      if (b.parent >= 0) continue;
      b.pos = q_yaw * b.pos + Vector3d(s.cameras.robot_x_m, s.cameras.robot_y_m, 0);
      b.quat = q_yaw * b.quat;
    }
    for (size_t i = first_robot; i < spec.bodies.size(); ++i)
      for (models::CameraDesc& c : spec.bodies[i].cameras) c.fovy_deg = s.cameras.fovy_deg;
    left_name = kLeftCameraArmar;
    right_name = kRightCameraArmar;
  } else {
    models::BodyDesc rig;
    rig.name = "stereo_rig";
    rig.pos = s.cameras.position_m;
    rig.quat = models::quatFromMatrix(lookAt(s.cameras.position_m, s.cameras.look_at_m));
    models::CameraDesc left, right;
    left.name = "rig_left";
    right.name = "rig_right";
    right.pos = Vector3d(s.cameras.baseline_m, 0, 0);
    left.fovy_deg = right.fovy_deg = s.cameras.fovy_deg;
    left.width_px = right.width_px = s.cameras.width;
    left.height_px = right.height_px = s.cameras.height;
    rig.cameras = {left, right};
    spec.bodies.push_back(rig);
    left_name = left.name;
    right_name = right.name;
  }

  const models::ModelDescription description(std::move(spec));
  SceneDecoration deco = decoration(s, shirt_geoms);
  deco.geom_groups = marker_groups;
  std::string mjcf = decorateMjcf(models::writeMjcf(description), deco);
  sim::Model compiled = sim::Model::fromMjcf(mjcf, s.name + "_scene.xml");
  StereoScene scene(std::move(mjcf), std::move(compiled));
  scene.first_human_body = 1;  // description body i is MuJoCo body i + 1; the MMM comes first
  scene.last_human_body = human_bodies;
  const mjModel* m = scene.model.get();
  scene.left_camera = scene.model.cameraId(left_name);
  scene.right_camera = scene.model.cameraId(right_name);
  if (scene.left_camera < 0 || scene.right_camera < 0)
    throw std::logic_error("stereo scene lacks camera " + left_name + " or " + right_name);

  for (int p = 0; p < kGtPointCount; ++p) {
    StereoScene::PointSource& src = scene.points[static_cast<size_t>(p)];
    src.id = scene.model.requireSite(kPointSites[p]);
    src.body = m->site_bodyid[src.id];
    scene.marker_geoms[static_cast<size_t>(p)] =
        options.ground_truth_markers ? scene.model.geomId(std::string("gt_marker_") + kPointNames[p]) : -1;
  }

  // Robot joints fixed for the whole sequence.
  std::string unknown;
  for (const auto& [name, value] : s.cameras.robot_joints) {
    int j = scene.model.jointId(name);
    if (j < 0) j = scene.model.jointId(models::mjcfSafeName(name));
    if (j < 0) {
      unknown += (unknown.empty() ? "" : ", ") + name;
      continue;
    }
    const double scale = m->jnt_type[j] == mjJNT_SLIDE ? 0.001 : 1.0;  // slides in mm in files
    scene.fixed_qpos.emplace_back(m->jnt_qposadr[j], value * scale);
  }
  if (!unknown.empty())
    throw InputError(s.source.string() + ": cameras.robot_joints: unknown ARMAR-III joint(s) " + unknown);
  scene.mmm_map = std::make_shared<const sim::QposMap>(mmmLayout(), scene.model);
  return scene;
}

void StereoScene::setPose(mjData* d, const double* mmm_frame) const {
  const mjModel* m = model.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  for (int i = 0; i < m->nv; ++i) d->qvel[i] = 0;
  for (const auto& [address, value] : fixed_qpos) d->qpos[address] = value;
  mmm_map->toQpos(mmm_frame, d->qpos);
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_camlight(m, d);
}

Eigen::Vector3d StereoScene::pointWorld(const mjData* d, int point) const {
  const PointSource& src = points[static_cast<size_t>(point)];
  const double* p = d->site_xpos + 3 * src.id;
  return {p[0], p[1], p[2]};
}

}  // namespace mmmsim::render

// Robot definitions (models/robot_definition.hpp): the shipped G1 file, clear errors for
// malformed ones, and the floating base rewritten as six joints (models/mjcf_floating_base.hpp)
// being the same kinematics as the original free joint.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>

#include <Eigen/Geometry>
#include <cstdint>
#include <fstream>
#include <random>

#include "cli_runner.hpp"
#include "g1_fixtures.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/validate/ground_track.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim {
namespace {

using models::RobotDefinition;

TEST(RobotDefinition, ShippedG1) {
  const auto def = models::builtinRobotDefinition("g1");
  ASSERT_TRUE(def);
  EXPECT_EQ(def->robot, "g1");
  EXPECT_EQ(def->floating_base_joint, "floating_base_joint");
  EXPECT_EQ(def->floor_geom, "floor");
  ASSERT_EQ(def->feet.size(), 2u);
  EXPECT_EQ(def->feet[0].site, "left_foot");
  EXPECT_EQ(def->feet[1].geoms, (std::vector<std::string>{"right_foot1_collision", "right_foot2_collision", "right_foot3_collision"}));
  EXPECT_TRUE(def->hasGround());
  EXPECT_EQ(def->segments.size(), 15u);
  EXPECT_EQ(def->segments.at("hand_left").robot_site, "left_palm");
  EXPECT_EQ(def->segments.at("thigh_right").mmm_body, "RH");
  EXPECT_EQ(def->retarget_reference, (std::map<std::string, double>{{"left_elbow_joint", M_PI / 2},
                                                                     {"right_elbow_joint", M_PI / 2},
                                                                     {"left_shoulder_roll_joint", 0.25},
                                                                     {"right_shoulder_roll_joint", -0.25}}));
  // G1: x forward, y left, z up → MMM x right, y forward, z up.
  const auto R = def->R_mmm_robot();
  Eigen::Matrix3d expected;
  expected << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  EXPECT_TRUE(R == expected) << R;
  EXPECT_FALSE(models::builtinRobotDefinition("nao"));
}

TEST(RobotDefinition, ShippedArmar3IsGeneratedWithoutFloatingBaseOrGround) {
  const auto def = models::builtinRobotDefinition("armar3");
  ASSERT_TRUE(def);
  EXPECT_EQ(def->robot, "armar3");
  EXPECT_TRUE(def->generated());
  EXPECT_EQ(def->mjcf_model, "armar3");
  EXPECT_EQ(def->profile, "armar3");
  EXPECT_EQ(def->collision_pairs, "generated");
  EXPECT_TRUE(def->floating_base_joint.empty());
  EXPECT_FALSE(def->hasGround());
  EXPECT_EQ(def->segments.size(), 10u);
  EXPECT_EQ(def->segments.at("pelvis").robot_body, "Platform");
  EXPECT_LT(def->segments.at("neck").weight, 0.1);
  EXPECT_EQ(def->segments.at("head").weight, 1.0);
  // The names embedded are the files of models/robots.
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(std::string(MMMSIM_SOURCE_DIR) + "/models/robots"))
    if (e.path().extension() == ".json") files.push_back(e.path().stem().string());
  std::sort(files.begin(), files.end());
  EXPECT_EQ(models::builtinRobotDefinitionNames(), files);
}

TEST(RobotDefinition, Armar3RobotIsItsDefinitionAndChecksAsBefore) {
  // check --robot armar3: the generated model with its allowed-collision list, the shipped
  // profile, Simox aliases, no ground; --robot-mjcf does not apply.
  const auto robot = validate::armar3Robot();
  EXPECT_EQ(validate::robotByNameAndMjcf("armar3", ""), robot);
  ASSERT_TRUE(robot->definition && robot->description && robot->default_profile);
  EXPECT_EQ(robot->layout, models::armar3Layout());
  EXPECT_EQ(robot->default_profile->source, "models/profiles/armar3.json");
  EXPECT_EQ(robot->alias.at("Hip_Pitch"), "Hip Pitch");
  EXPECT_FALSE(robot->ground);
  EXPECT_EQ(robot->description->excludes().size(), 35u);  // models/README.md: 26 adjacent + 9 zero pose
  EXPECT_THROW(validate::robotByNameAndMjcf("armar3", "x.xml"), UsageError);
  // The definition file itself works the same (no --robot-mjcf).
  const auto from_file = validate::robotByNameAndMjcf(std::string(MMMSIM_SOURCE_DIR) + "/models/robots/armar3.json", "");
  EXPECT_EQ(from_file->name, "armar3");
  EXPECT_EQ(from_file->model->nbody, robot->model->nbody);
  EXPECT_EQ(from_file->model->nexclude, robot->model->nexclude);
  EXPECT_THROW(validate::robotByNameAndMjcf(std::string(MMMSIM_SOURCE_DIR) + "/models/robots/armar3.json", "x.xml"), UsageError);
}

TEST(RobotDefinition, WorldFrameOfARobotInTheMmmsOwnFrameIsTheIdentity) {
  const RobotDefinition d = RobotDefinition::parse(
      R"({"robot": "r", "mjcf": {"source": "user"}, "world_frame": {"forward": "+y", "left": "-x", "up": "+z"}})", "r.json");
  EXPECT_TRUE(d.R_mmm_robot() == Eigen::Matrix3d::Identity()) << d.R_mmm_robot();
  EXPECT_FALSE(d.hasGround());
  EXPECT_TRUE(d.floating_base_joint.empty());
}

TEST(RobotDefinition, EveryShippedSegmentNamesARealBody) {
  const auto def = models::builtinRobotDefinition("g1");
  const sim::Model& m = test::g1Robot()->model;
  for (const auto& [segment, c] : def->segments) {
    EXPECT_GE(m.bodyId(c.robot_body), 0) << segment;
    if (!c.robot_site.empty()) {
      EXPECT_GE(m.siteId(c.robot_site), 0) << segment;
    }
  }
}

TEST(RobotDefinition, MalformedFilesNameTheFileAndTheProblem) {
  const std::string ok_head = R"({"robot": "r", "mjcf": {"source": "user"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"})";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"{", "not valid JSON"},
      {R"({"mjcf": {"source": "user"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}})", "missing key 'robot'"},
      {ok_head + R"(, "colour": 1})", "unknown key 'colour'"},
      {ok_head + R"(, "floor": {"geom": "floor"}})", "feet and floor go together"},
      {R"({"robot": "r", "mjcf": {"source": "user"}, "world_frame": {"forward": "+x", "left": "+x", "up": "+z"}})", "three different axes"},
      {R"({"robot": "r", "mjcf": {"source": "user"}, "world_frame": {"forward": "+x", "left": "-y", "up": "+z"}})", "right-handed"},
      {R"({"robot": "r", "mjcf": {"source": "user"}, "world_frame": {"forward": "x", "left": "+y", "up": "+z"}})", "one of +x"},
      {ok_head + R"(, "ground_checks": {"slip_mm": -1}})", "ground_checks.slip_mm must be a finite non-negative number"},
      {ok_head + R"(, "ground_checks": {"slip": 1}})", "ground_checks: unknown key 'slip'"},
      {ok_head + R"(, "floor": {"geom": "floor"}, "feet": [{"name": "l", "body": "b", "site": "s", "geoms": []}]})", "feet[0].geoms"},
      {ok_head + R"(, "segments": {"pelvis": {"robot": "pelvis"}}})", "segments.pelvis: missing key 'mmm'"},
      {R"({"robot": "r", "mjcf": {"source": "web"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}})", "mjcf.source"},
      {R"({"robot": "r", "mjcf": {"source": "generated"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}})", "missing key 'model'"},
      {R"({"robot": "r", "mjcf": {"source": "user", "model": "armar3"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}})", "mjcf.model"},
      {ok_head + R"(, "collision_pairs": "generated"})", "collision_pairs"},
      {ok_head + R"(, "retarget_options": {"landmark_wieght": 1}})", "retarget_options: unknown key 'landmark_wieght'"},
      {ok_head + R"(, "retarget_options": {"pelvis_weight": -1}})", "retarget_options.pelvis_weight"},
      {ok_head + R"(, "retarget_options": {"max_iterations": 2.5}})", "max_iterations must be a positive integer"},
      {ok_head + R"(, "segments": {"pelvis": {"mmm": "root", "robot": "p", "weight": -0.1}}})", "segments.pelvis.weight"},
      {ok_head + R"(, "profile": ""})", "profile must be a non-empty string"},
      {ok_head + R"(, "retarget_reference": {"joints": {"knee": "bent"}}})", "retarget_reference.joints.knee must be a finite number"},
      {ok_head + R"(, "retarget_reference": {"knee": 1}})", "retarget_reference: unknown key 'knee'"},
      {ok_head + R"(, "retarget_reference": {}})", "retarget_reference.joints must be an object"},
  };
  for (const auto& [text, what] : cases) {
    try {
      RobotDefinition::parse(text, "bad.json");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_EQ(msg.rfind("bad.json: ", 0), 0u) << msg;
      EXPECT_NE(msg.find(what), std::string::npos) << msg << " (wanted: " << what << ")";
    }
  }
  EXPECT_THROW(RobotDefinition::load("/nonexistent/robot.json"), InputError);
}

TEST(RobotDefinition, NamesTheModelLacksAreInputErrors) {
  RobotDefinition def = *models::builtinRobotDefinition("g1");
  def.source = "mine.json";
  def.floor_geom = "ground";
  try {
    validate::robotFromDefinition(def, test::g1SceneXml());
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("mine.json: floor.geom 'ground' is not in the model"), std::string::npos) << e.what();
  }
  def = *models::builtinRobotDefinition("g1");
  def.floating_base_joint = "left_knee_joint";
  EXPECT_THROW(validate::robotFromDefinition(def, test::g1SceneXml()), InputError);
  EXPECT_THROW(validate::robotFromDefinition(*models::builtinRobotDefinition("g1"), "/nonexistent/scene.xml"), InputError);
}

TEST(RobotDefinition, SixJointBaseHasTheFreeJointsKinematics) {
  // The same pose in both models: free joint (position, quaternion) vs base_x … base_roll.
  const sim::Model original = sim::Model::fromFile(test::g1SceneXml());
  const validate::Robot& r = *test::g1Robot();
  ASSERT_EQ(original.nq(), 36);
  ASSERT_EQ(r.model.nq(), 35);
  ASSERT_EQ(original->nbody, r.model->nbody);
  sim::Data d_free(original), d_six(r.model);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d p(u(rng), u(rng), 1 + u(rng));
    const Eigen::Quaterniond q = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    std::vector<double> hinges(29);
    for (double& h : hinges) h = 0.5 * u(rng);
    double* qf = d_free->qpos;
    qf[0] = p.x(), qf[1] = p.y(), qf[2] = p.z(), qf[3] = q.w(), qf[4] = q.x(), qf[5] = q.y(), qf[6] = q.z();
    const Eigen::Vector3d ypr = decomposeEuler(EulerSequence{{Axis::Z, Axis::Y, Axis::X}}, q.toRotationMatrix()).solution[0];
    double* qs = d_six->qpos;
    qs[0] = p.x(), qs[1] = p.y(), qs[2] = p.z(), qs[3] = ypr[0], qs[4] = ypr[1], qs[5] = ypr[2];
    for (int i = 0; i < 29; ++i) qf[7 + i] = qs[6 + i] = hinges[static_cast<size_t>(i)];
    d_free.kinematics();
    d_six.kinematics();
    for (int i = 0; i < 3 * original->ngeom; ++i) worst = std::max(worst, std::abs(d_free->geom_xpos[i] - d_six->geom_xpos[i]));
    for (int i = 0; i < 9 * original->ngeom; ++i) worst = std::max(worst, std::abs(d_free->geom_xmat[i] - d_six->geom_xmat[i]));
    for (int i = 0; i < 3 * original->nsite; ++i) worst = std::max(worst, std::abs(d_free->site_xpos[i] - d_six->site_xpos[i]));
  }
  EXPECT_LT(worst, 1e-12);
  // The keyframes were converted: home stands at 0.783675 m, unrotated.
  const int home = mj_name2id(r.model.get(), mjOBJ_KEY, "home");
  ASSERT_GE(home, 0);
  const double* k = r.model->key_qpos + home * r.model->nq;
  EXPECT_EQ(std::vector<double>(k, k + 7), (std::vector<double>{0, 0, 0.783675, 0, 0, 0, -0.1}));
  // Same masses (the dynamics future --dynamics needs).
  for (int b = 0; b < original->nbody; ++b) EXPECT_EQ(original->body_mass[b], r.model->body_mass[b]);
}

}  // namespace
}  // namespace mmmsim

namespace mmmsim {
namespace {

/// A binary STL tetrahedron with corners (0,0,0), (s,0,0), (0,s,0), (0,0,s), faces outward.
void writeTetrahedronStl(const std::string& path, float s) {
  const float A[3] = {0, 0, 0}, B[3] = {s, 0, 0}, C[3] = {0, s, 0}, D[3] = {0, 0, s};
  const float* faces[4][3] = {{A, C, B}, {A, B, D}, {A, D, C}, {B, C, D}};
  std::ofstream out(path, std::ios::binary);
  const std::string header(80, ' ');
  out.write(header.data(), 80);
  const uint32_t n = 4;
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (auto& f : faces) {
    const float normal[3] = {0, 0, 0};
    out.write(reinterpret_cast<const char*>(normal), 12);
    for (const float* v : f) out.write(reinterpret_cast<const char*>(v), 12);
    const uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

TEST(RobotDefinition, RewriteExpandsNestedIncludesFindsMeshesAndConvertsKeys) {
  // main.xml includes robot.xml, which includes assets.xml (paths relative to main.xml, as MuJoCo
  // has them); the mesh is found through main.xml's relative meshdir; the key's quaternion (a turn
  // about x) becomes yaw 0, pitch 0, roll = the angle.
  test::TempDir dir;
  std::filesystem::create_directories(dir.path / "meshes");
  writeTetrahedronStl(dir / "meshes/tet.stl", 0.1f);
  std::ofstream(dir / "assets.xml") << R"(<mujoco><asset><mesh name="tet" file="tet.stl"/></asset></mujoco>)";
  std::ofstream(dir / "robot.xml") << R"(<mujoco>
  <include file="assets.xml"/>
  <worldbody>
    <body name="base" pos="0 0 1" quat="0 1 0 0">
      <freejoint name="root"/>
      <geom name="hull" type="mesh" mesh="tet"/>
      <body name="leg" pos="0 0 -0.3">
        <joint name="knee" type="hinge" axis="0 1 0"/>
        <geom name="sole" type="sphere" size="0.05"/>
        <site name="foot"/>
      </body>
    </body>
  </worldbody></mujoco>)";
  std::ofstream(dir / "main.xml") << R"(<mujoco model="tet robot"><compiler meshdir="meshes"/>
  <include file="robot.xml"/>
  <worldbody><geom name="floor" type="plane" size="2 2 0.1"/></worldbody>
  <keyframe><key name="tilted" qpos="0.1 0.2 0.5 0.9553364891 0.2955202067 0 0 0.4"/></keyframe>
</mujoco>)";
  const RobotDefinition def = RobotDefinition::parse(R"({"robot": "tet", "mjcf": {"source": "user"},
    "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}, "floating_base": {"joint": "root"},
    "floor": {"geom": "floor"}, "feet": [{"name": "only", "body": "leg", "site": "foot", "geoms": ["sole"]}]})", "tet.json");
  const auto robot = validate::robotFromDefinition(def, dir / "main.xml");
  const mjModel* m = robot->model.get();
  ASSERT_EQ(m->nq, 7);
  EXPECT_EQ(robot->layout->componentName(6), "knee");
  const double* k = m->key_qpos;
  const std::vector<double> expected{0.1, 0.2, 0.5, 0, 0, 0.6, 0.4};  // roll 0.6 rad = the quaternion's angle
  for (int i = 0; i < 7; ++i) EXPECT_NEAR(k[i], expected[static_cast<size_t>(i)], 1e-9) << i;
  // The mesh's lowest point at the key: the tetrahedron's corners turned by Rx(0.6) about the base.
  sim::Data d(robot->model);
  std::copy(k, k + 7, d->qpos);
  d.kinematics();
  const int hull = robot->model.geomId("hull");
  const Eigen::Matrix3d R = Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitX()).toRotationMatrix();
  double lowest = INFINITY;
  for (const Eigen::Vector3d& v : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.1, 0, 0), Eigen::Vector3d(0, 0.1, 0), Eigen::Vector3d(0, 0, 0.1)})
    lowest = std::min(lowest, 0.5 + (R * v).z());
  EXPECT_NEAR(validate::lowestPointAboveFloor_m(*m, *d.get(), hull, robot->ground->floor_geom), lowest, 1e-6);
  ASSERT_EQ(robot->ground->robot_geoms.size(), 2u);  // hull and sole collide by contype
}

}  // namespace
}  // namespace mmmsim

// Robot definitions (models/robot_definition.hpp): the shipped G1 file, clear errors for
// malformed ones, and the floating base rewritten as six joints (models/mjcf_floating_base.hpp)
// being the same kinematics as the original free joint.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <random>

#include "g1_fixtures.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/robot_definition.hpp"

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
  // G1: x forward, y left, z up → MMM x right, y forward, z up.
  const auto R = def->R_mmm_robot();
  const std::array<std::array<double, 3>, 3> expected{{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  EXPECT_EQ(R, expected);
  EXPECT_FALSE(models::builtinRobotDefinition("nao"));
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
      {R"({"robot": "r", "mjcf": {"source": "generated"}, "world_frame": {"forward": "+x", "left": "+y", "up": "+z"}})", "mjcf.source"},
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

// ARMAR-III model: zero-pose joint positions and axes (kinematics_facts §1.6), Simox limits as
// MJCF ranges (§1.2–1.4), masses, cameras, TCP sites, names and the joint layout.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;
using Eigen::Vector3d;

namespace {

const models::ModelDescription& armar() {
  static const models::ModelDescription d = models::buildArmar3();
  return d;
}

struct Expected {
  const char* joint;
  Vector3d p_mm;
  Vector3d axis;  // world axis at q = 0 (zero vector: not given)
};

// kinematics_facts.md §1.6 (mm; the axes with the ±0.26/0.97 components as cos/sin 15°).
const double c15 = std::cos(15.0 * M_PI / 180.0), s15 = std::sin(15.0 * M_PI / 180.0);
const std::vector<Expected> kZeroPose = {
    {"Yaw_Platform", {0, 0, 0}, {0, 0, 1}},
    {"Hip_Pitch", {0, 158, 890}, {1, 0, 0}},
    {"Hip_Roll", {0, 158, 890}, {0, 1, 0}},
    {"Hip_Yaw", {0, 158, 890}, {0, 0, 1}},
    {"Neck_1_Pitch", {0, 123, 1493}, {1, 0, 0}},
    {"Neck_2_Roll", {0, 123, 1493}, {0, 1, 0}},
    {"Neck_3_Yaw", {0, 123, 1493}, {0, 0, 1}},
    {"Head_Tilt", {0, 123, 1613}, {1, 0, 0}},
    {"Cameras", {0, 223, 1667.5}, {-1, 0, 0}},
    {"Eye_Left", {-46.5, 223, 1667.5}, {0, 0, -1}},
    {"Eye_Right", {46.5, 223, 1667.5}, {0, 0, -1}},
    {"Shoulder_1_L", {-232, 123, 1375}, {-1, 0, 0}},
    {"Shoulder_2_L", {-232, 123, 1375}, {0, -1, 0}},
    {"Upperarm_L", {-232, 123, 1375}, {s15, 0, c15}},
    {"Elbow_L", {-312.2, 143, 1075.6}, {c15, 0, -s15}},
    {"Underarm_L", {-319.5, 143, 1077.5}, {0, -1, 0}},
    {"Wrist_1_L", {-319.5, 383, 1077.5}, {-s15, 0, -c15}},
    {"Wrist_2_L", {-319.5, 383, 1077.5}, {-c15, 0, s15}},
    {"Shoulder_1_R", {232, 123, 1375}, {-1, 0, 0}},
    {"Shoulder_2_R", {232, 123, 1375}, {0, -1, 0}},
    {"Upperarm_R", {232, 123, 1375}, {-s15, 0, c15}},
    {"Elbow_R", {312.2, 143, 1075.6}, {c15, 0, s15}},
    {"Underarm_R", {319.5, 143, 1077.5}, {0, -1, 0}},
    {"Wrist_1_R", {319.5, 383, 1077.5}, {s15, 0, -c15}},
    {"Wrist_2_R", {319.5, 383, 1077.5}, {-c15, 0, -s15}},
};

}  // namespace

TEST(Armar3, ZeroPoseJointPositionsAndAxesMatchTheSimoxFacts) {
  const models::ModelDescription& d = armar();
  const auto frames = models::jointFrames(d, Eigen::VectorXd::Zero(d.dof()));
  for (const Expected& e : kZeroPose) {
    const int q = d.jointIndex(e.joint);
    ASSERT_GE(q, 0) << e.joint;
    const Vector3d p_mm = frames[static_cast<size_t>(q)].anchor_world_m * 1000.0;
    EXPECT_LT((p_mm - e.p_mm).norm(), 1.0) << e.joint << " at " << p_mm.transpose();
    EXPECT_LT((frames[static_cast<size_t>(q)].axis_world - e.axis).norm(), 2e-3) << e.joint;
  }
  // The same through MuJoCo (xanchor, xaxis).
  const sim::Model m = sim::Model::fromDescription(d);
  sim::Data data(m);
  std::vector<double> q0(27, 0.0);
  data.setQpos(q0.data());
  for (const Expected& e : kZeroPose) {
    const int j = m.requireJoint(e.joint);
    const Vector3d p_mm = Eigen::Map<const Vector3d>(data->xanchor + 3 * j) * 1000.0;
    EXPECT_LT((p_mm - e.p_mm).norm(), 1.0) << e.joint;
  }
}

TEST(Armar3, HandSitesAndCamerasSitWhereTheSimoxModelPutsThem) {
  const models::ModelDescription& d = armar();
  const auto poses = models::forwardKinematics(d, Eigen::VectorXd::Zero(d.dof()));
  EXPECT_LT((models::siteWorldPosition(d, poses, "TCP_L") * 1000 - Vector3d(-319.5, 513, 1077.5)).norm(), 1.0);
  EXPECT_LT((models::siteWorldPosition(d, poses, "TCP_R") * 1000 - Vector3d(319.5, 513, 1077.5)).norm(), 1.0);
  const sim::Model m = sim::Model::fromDescription(d);
  sim::Data data(m);
  std::vector<double> q0(27, 0.0);
  data.setQpos(q0.data());
  const int left = m.cameraId("EyeLeftCamera"), right = m.cameraId("EyeRightCamera");
  ASSERT_GE(left, 0);
  ASSERT_GE(right, 0);
  const Vector3d pl = Eigen::Map<const Vector3d>(data->cam_xpos + 3 * left) * 1000.0;
  const Vector3d pr = Eigen::Map<const Vector3d>(data->cam_xpos + 3 * right) * 1000.0;
  EXPECT_LT((pl - Vector3d(-46.5, 243, 1667.5)).norm(), 1.0) << pl.transpose();
  EXPECT_LT((pr - Vector3d(46.5, 243, 1667.5)).norm(), 1.0) << pr.transpose();
  EXPECT_NEAR((pl - pr).norm(), 93.0, 1e-6);  // baseline
  for (int cam : {left, right}) {
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(data->cam_xmat + 9 * cam);
    EXPECT_LT((-R.col(2) - Vector3d::UnitY()).norm(), 1e-12);  // looks along world +y
    EXPECT_LT((R.col(1) - Vector3d::UnitZ()).norm(), 1e-12);   // image up = world up
    EXPECT_LT((R.col(0) - Vector3d::UnitX()).norm(), 1e-12);   // image right = robot's right
    EXPECT_DOUBLE_EQ(m->cam_fovy[cam], 48.5);
  }
  models::Armar3Params wide;
  wide.fovy_deg = 60;
  wide.allowed_collisions = false;
  const sim::Model mw = sim::Model::fromDescription(models::buildArmar3(wide));
  EXPECT_DOUBLE_EQ(mw->cam_fovy[mw.cameraId("EyeLeftCamera")], 60.0);
}

TEST(Armar3, EachSimoxLimitIsTheMjcfRangeOfItsJoint) {
  // Simox limits in degrees (kinematics_facts §1.2–1.4; the first value where versions differ).
  const std::map<std::string, std::pair<double, double>> simox = {
      {"Yaw_Platform", {-360, 360}}, {"Hip Pitch", {-45, 45}},      {"Hip Roll", {-45, 45}},
      {"Hip Yaw", {-45, 45}},        {"Neck_1_Pitch", {-45, 45}},   {"Neck_2_Roll", {-45, 45}},
      {"Neck_3_Yaw", {-45, 45}},     {"Head_Tilt", {-45, 45}},      {"Cameras", {-30, 45}},
      {"Eye_Left", {-30, 30}},       {"Eye_Right", {-30, 30}},      {"Shoulder 1 L", {-106.91, 80}},
      {"Shoulder 2 L", {-94.62, 13.85}}, {"Upperarm L", {-69.65, 108.25}}, {"Elbow L", {-122.96, 55}},
      {"Underarm L", {-108.25, 69.65}},  {"Wrist 1 L", {-29.36, 24.11}},   {"Wrist 2 L", {-38.4, 44.32}},
      {"Shoulder 1 R", {-106.94, 80}},   {"Shoulder 2 R", {-13.85, 94.62}}, {"Upperarm R", {-108.11, 73.94}},
      {"Elbow R", {-114.58, 55}},        {"Underarm R", {-69.65, 108.25}},  {"Wrist 1 R", {-29.18, 29.88}},
      {"Wrist 2 R", {-30.9, 50.87}},
  };
  const sim::Model m = sim::Model::fromMjcf(models::writeMjcf(armar()), "armar3.xml");
  int checked = 0;
  for (const auto& [name, range] : simox) {
    const int j = m.requireJoint(models::mjcfSafeName(name));
    EXPECT_TRUE(m->jnt_limited[j]) << name;
    EXPECT_NEAR(m->jnt_range[2 * j], range.first * M_PI / 180.0, 1e-12) << name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], range.second * M_PI / 180.0, 1e-12) << name;
    ++checked;
  }
  EXPECT_EQ(checked, 25);
  // The platform slides are unlimited (Simox's 0..5000 / 0..10000 mm are workspace bounds).
  EXPECT_FALSE(m->jnt_limited[m.requireJoint("X_Platform")]);
  EXPECT_FALSE(m->jnt_limited[m.requireJoint("Y_Platform")]);
  EXPECT_EQ(m->jnt_type[m.requireJoint("X_Platform")], mjJNT_SLIDE);
}

TEST(Armar3, MassesAreTheSimoxMasses) {
  const models::ModelDescription& d = armar();
  const std::map<std::string, double> mass = {
      {"Platform", 100},         {"Hip_Pitch", 10},       {"Hip_Roll", 10},           {"Hip_Yaw", 15.415},
      {"Head_Base", 4},          {"Neck_1_Pitch", 4},     {"Neck_2_Roll", 2},         {"Neck_3_Yaw", 2},
      {"Head_Tilt", 6.79877},    {"Shoulder_1_L", 3.65},  {"Shoulder_2_L", 2.5},      {"Upperarm_L", 1.55685},
      {"Elbow_L", 1.15744},      {"Underarm_L", 2.26566087}, {"Wrist_1_L", 1.29945309}, {"Hand_L", 6.6},
      {"Shoulder_1_R", 3.65},    {"Hand_R", 6.6},
  };
  for (const auto& [body, kg] : mass) {
    const int b = d.bodyIndex(body);
    ASSERT_GE(b, 0) << body;
    EXPECT_DOUBLE_EQ(d.body(b).mass, kg) << body;
  }
  EXPECT_NEAR(d.totalMass(), 192.3, 0.5);  // §1.7 plus the documented placeholders
}

TEST(Armar3, LayoutIsTheQposOrderWithSimoxNamesMadeSafe) {
  const models::ModelDescription& d = armar();
  const LayoutPtr& layout = models::armar3Layout();
  ASSERT_EQ(layout->dof(), 27);
  ASSERT_EQ(d.dof(), 27);
  for (int i = 0; i < 27; ++i) EXPECT_EQ(layout->componentName(i), d.joint(i).name) << i;
  EXPECT_EQ(layout->componentKind(0), JointKind::Translation);
  EXPECT_EQ(layout->componentKind(1), JointKind::Translation);
  EXPECT_EQ(layout->componentKind(2), JointKind::Rotation);
  EXPECT_EQ(models::mjcfSafeName("Shoulder 1 L"), "Shoulder_1_L");
  EXPECT_EQ(models::mjcfSafeName("Neck_1_Pitch"), "Neck_1_Pitch");
  EXPECT_EQ(models::armar3JointAliases().at("Hip Pitch"), "Hip_Pitch");
  EXPECT_EQ(models::armar3SimoxJointNames()[3], "Hip Pitch");
  // One name map each way: MJCF joint (layout component) → Simox name is the reverse of the aliases.
  ASSERT_EQ(models::armar3SimoxNameOfJoint().size(), 27u);
  for (int i = 0; i < 27; ++i) {
    const std::string& simox = models::armar3SimoxNameOfJoint().at(layout->componentName(i));
    EXPECT_EQ(simox, models::armar3SimoxJointNames()[static_cast<size_t>(i)]);
    EXPECT_EQ(models::armar3JointAliases().at(simox), layout->componentName(i));
  }
  for (int i = 0; i < 27; ++i) {
    EXPECT_DOUBLE_EQ(d.joint(i).velocity_limit, 1.0);
    EXPECT_DOUBLE_EQ(d.joint(i).acceleration_limit, 10.0);
  }
}

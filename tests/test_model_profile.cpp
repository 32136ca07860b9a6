// RobotProfile: the shipped ARMAR-III profile, overrides, and clear errors.
#include <gtest/gtest.h>

#include <fstream>

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/robot_profile.hpp"

using namespace mmmsim;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
models::ModelDescription bareArmar() {
  models::Armar3Params p;
  p.allowed_collisions = false;
  return models::buildArmar3(p);
}
}  // namespace

TEST(RobotProfile, ShippedArmar3ProfileNamesEveryJointWithSimoxValues) {
  const models::RobotProfile& p = models::armar3DefaultProfile();
  EXPECT_EQ(p.robot, "armar3");
  EXPECT_EQ(p.joints.size(), 27u);
  for (const std::string& n : models::armar3SimoxJointNames()) {
    ASSERT_TRUE(p.joints.count(n)) << n;
    const models::JointLimits l = p.limitsFor(models::mjcfSafeName(n), n);
    EXPECT_DOUBLE_EQ(*l.velocity_limit, 1.0) << n;
    EXPECT_DOUBLE_EQ(*l.acceleration_limit, 10.0) << n;
    EXPECT_DOUBLE_EQ(*l.position_margin, 0.005) << n;
    EXPECT_FALSE(l.torque_limit) << n;
  }
  // The embedded text is the file in the source tree.
  std::ifstream in(std::string(MMMSIM_SOURCE_DIR) + "/models/profiles/armar3.json");
  std::stringstream s;
  s << in.rdbuf();
  EXPECT_EQ(s.str(), models::armar3ProfileJson());
  // Applying it changes nothing, since the model carries the same values.
  const models::ModelDescription d = bareArmar();
  const models::ModelDescription applied = p.apply(d, models::armar3JointAliases());
  for (int i = 0; i < d.dof(); ++i) EXPECT_DOUBLE_EQ(applied.joint(i).velocity_limit, d.joint(i).velocity_limit);
}

TEST(RobotProfile, OverridesApplyByEitherName) {
  const models::RobotProfile p = models::RobotProfile::parse(R"({
      "robot": "armar3",
      "defaults": {"velocity_limit": 0.5},
      "joints": {"Elbow L": {"velocity_limit": 0.8, "torque_limit": 20, "range": [-1, 0.5]},
                 "Hip_Pitch": {"acceleration_limit": 2}}})",
                                                              "user.json");
  const models::ModelDescription d = p.apply(bareArmar(), models::armar3JointAliases());
  const models::JointDesc& elbow = d.joint(d.jointIndex("Elbow_L"));
  EXPECT_DOUBLE_EQ(elbow.velocity_limit, 0.8);
  EXPECT_DOUBLE_EQ(*elbow.torque_limit, 20.0);
  EXPECT_DOUBLE_EQ(elbow.range_lo, -1.0);
  EXPECT_DOUBLE_EQ(elbow.range_hi, 0.5);
  EXPECT_DOUBLE_EQ(d.joint(d.jointIndex("Hip_Pitch")).acceleration_limit, 2.0);
  EXPECT_DOUBLE_EQ(d.joint(d.jointIndex("Hip_Pitch")).velocity_limit, 0.5);  // default
  EXPECT_DOUBLE_EQ(d.joint(d.jointIndex("Wrist_1_R")).acceleration_limit, 10.0);  // untouched
}

TEST(RobotProfile, BadProfilesGiveClearErrors) {
  const auto parse = [](const std::string& text) { return models::RobotProfile::parse(text, "p.json"); };
  EXPECT_NE(errorOf([&] { parse("{"); }).find("p.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf([&] { parse(R"({"joints": {}})"); }).find("\"robot\""), std::string::npos);
  EXPECT_NE(errorOf([&] { parse(R"({"robot": "x", "joints": {"a": {"velocity": 1}}})"); }).find("unknown key 'velocity'"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { parse(R"({"robot": "x", "joints": {"a": {"velocity_limit": -1}}})"); }).find("non-negative"),
            std::string::npos);
  EXPECT_NE(errorOf([&] { parse(R"({"robot": "x", "joints": {"a": {"range": [1, 0]}}})"); }).find("lo <= hi"),
            std::string::npos);
  const models::RobotProfile unknown = parse(R"({"robot": "armar3", "joints": {"Elbow X": {}, "Knee": {}}})");
  const std::string e = errorOf([&] { unknown.apply(bareArmar(), models::armar3JointAliases()); });
  EXPECT_NE(e.find("p.json"), std::string::npos) << e;
  EXPECT_NE(e.find("'Elbow X'"), std::string::npos) << e;
  EXPECT_NE(e.find("'Knee'"), std::string::npos) << e;
  EXPECT_NE(errorOf([] { models::RobotProfile::load("/nonexistent/profile.json"); }), "");
}

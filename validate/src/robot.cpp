#include "mmmsim/validate/robot.hpp"

#include <algorithm>
#include <cmath>
#include <mutex>
#include <set>

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mjcf_floating_base.hpp"

namespace mmmsim::validate {

std::shared_ptr<const Robot> armar3Robot() {
  static std::once_flag once;
  static std::shared_ptr<const Robot> robot;
  std::call_once(once, [] {
    // buildArmar3() carries the generated allowed-collision list as contact excludes.
    models::ModelDescription description = models::buildArmar3();
    const std::map<std::string, std::string>& alias = models::armar3SimoxNameOfJoint();
    const LayoutPtr& layout = models::armar3Layout();
    robot = std::make_shared<const Robot>(Robot{"armar3", sim::Model::fromDescription(description), layout, description,
                                                models::armar3DefaultProfile(), alias, std::nullopt, std::nullopt});
  });
  return robot;
}

std::shared_ptr<const Robot> robotByName(const std::string& name) {
  if (name == "armar3") return armar3Robot();
  throw UsageError("unknown robot '" + name + "' (known: armar3; or give --model FILE.xml)");
}

std::shared_ptr<const Robot> robotFromMjcfFile(const std::filesystem::path& path) {
  sim::Model model = sim::Model::fromFile(path.string());
  const char* name = model->nnames > 0 ? model->names : "";  // the model's name comes first in names
  std::string robot_name = name && *name ? name : path.stem().string();
  LayoutPtr layout = layoutOfModel(*model.get(), robot_name);
  return std::make_shared<const Robot>(Robot{robot_name, std::move(model), layout, std::nullopt, std::nullopt, {}, std::nullopt, std::nullopt});
}

std::shared_ptr<const Robot> robotFromDefinition(const models::RobotDefinition& def, const std::filesystem::path& mjcf) {
  sim::Model model = sim::Model::fromFile(mjcf.string());
  if (!def.floating_base_joint.empty()) {
    const int id = model.jointId(def.floating_base_joint);
    if (id < 0 || model->jnt_type[id] != mjJNT_FREE)
      throw InputError(def.source + ": floating_base.joint '" + def.floating_base_joint + "' is not a free joint of " + mjcf.string());
    models::FloatingBaseRewrite rw{def.floating_base_joint, model->jnt_qposadr[id], {}};
    for (int k = 0; k < model->nkey; ++k) rw.key_qpos.emplace_back(model->key_qpos + k * model->nq, model->key_qpos + (k + 1) * model->nq);
    model = sim::Model::fromMjcf(models::mjcfWithFloatingBaseJoints(mjcf, rw), mjcf.string());
  }
  LayoutPtr layout = layoutOfModel(*model.get(), def.robot);
  std::optional<GroundSetup> ground;
  if (def.hasGround()) ground = groundSetupFor(*model.get(), def);
  return std::make_shared<const Robot>(Robot{def.robot, std::move(model), layout, std::nullopt, std::nullopt, {}, def, std::move(ground)});
}

namespace {

/// The largest |force| · |gear| of the force-limited actuators that drive joint `joint_id` directly.
double actuatorTorqueLimit(const mjModel& m, int joint_id) {
  double limit = kUnlimited;
  for (int a = 0; a < m.nu; ++a) {
    if (m.actuator_trntype[a] != mjTRN_JOINT || m.actuator_trnid[2 * a] != joint_id || !m.actuator_forcelimited[a]) continue;
    const double f = std::max(std::abs(m.actuator_forcerange[2 * a]), std::abs(m.actuator_forcerange[2 * a + 1])) * std::abs(m.actuator_gear[6 * a]);
    limit = limit == kUnlimited ? f : std::max(limit, f);
  }
  return limit;
}

}  // namespace

Limits robotLimits(const Robot& robot, const Trajectory& trajectory, const models::RobotProfile* profile) {
  Limits limits = limitsFromModel(*robot.model.get(), trajectory);
  if (robot.definition)
    for (size_t i = 0; i < trajectory.joints.size(); ++i)
      limits.joint[i].torque = actuatorTorqueLimit(*robot.model.get(), trajectory.joints[i].joint_id);
  if (robot.description) {
    for (size_t i = 0; i < trajectory.joints.size(); ++i) {
      const int q = robot.description->jointIndex(trajectory.joints[i].name);
      if (q < 0) continue;
      const models::JointDesc& j = robot.description->joint(q);
      JointLimit& l = limits.joint[i];
      if (j.limited) l.lo = j.range_lo, l.hi = j.range_hi;
      if (j.velocity_limit > 0) l.velocity = j.velocity_limit;
      if (j.acceleration_limit > 0) l.acceleration = j.acceleration_limit;
      if (j.torque_limit) l.torque = *j.torque_limit;
    }
  }
  const models::RobotProfile* p = profile ? profile : (robot.default_profile ? &*robot.default_profile : nullptr);
  if (!p) return limits;
  std::set<std::string> known;
  for (const JointBinding& b : trajectory.joints) {
    known.insert(b.name);
    if (auto a = robot.alias.find(b.name); a != robot.alias.end()) known.insert(a->second);
  }
  for (const auto& [name, value] : p->joints)
    if (!known.count(name)) throw InputError(p->source + ": joint '" + name + "' is not a joint of robot " + robot.name);
  for (size_t i = 0; i < trajectory.joints.size(); ++i) {
    const std::string& name = trajectory.joints[i].name;
    const auto a = robot.alias.find(name);
    const models::JointLimits jl = p->limitsFor(name, a != robot.alias.end() ? a->second : std::string());
    JointLimit& l = limits.joint[i];
    if (jl.velocity_limit) l.velocity = *jl.velocity_limit;
    if (jl.acceleration_limit) l.acceleration = *jl.acceleration_limit;
    if (jl.torque_limit) l.torque = *jl.torque_limit;
    if (jl.position_margin) l.margin = *jl.position_margin;
    if (jl.range_lo) l.lo = *jl.range_lo;
    if (jl.range_hi) l.hi = *jl.range_hi;
  }
  return limits;
}

std::shared_ptr<const Robot> robotByNameAndMjcf(const std::string& robot, const std::string& robot_mjcf) {
  if (robot == "armar3") {
    if (!robot_mjcf.empty()) throw UsageError("--robot armar3 is generated by mmmsim: --robot-mjcf does not apply");
    return robotByName(robot);
  }
  const bool is_file = std::filesystem::path(robot).extension() == ".json";
  std::optional<models::RobotDefinition> def = is_file ? models::RobotDefinition::load(robot) : models::builtinRobotDefinition(robot);
  if (!def) throw UsageError("unknown robot '" + robot + "' (known: armar3, g1; or a robot definition .json; or --model FILE.xml)");
  if (robot_mjcf.empty())
    throw UsageError("--robot " + robot + " needs --robot-mjcf PATH" + (def->mjcf_hint.empty() ? "" : " (" + def->mjcf_hint + ")"));
  return robotFromDefinition(*def, robot_mjcf);
}

}  // namespace mmmsim::validate

#include "mmmsim/core/joint_layout.hpp"

#include <set>
#include <stdexcept>

#include "mmmsim/core/error.hpp"

namespace mmmsim {

JointLayout::JointLayout(std::string name, std::vector<JointSpec> joints)
    : name_(std::move(name)), joints_(std::move(joints)) {
  std::set<std::string> seen_joints, seen_components;
  for (JointSpec& j : joints_) {
    if (!seen_joints.insert(j.name).second) throw std::invalid_argument("duplicate joint " + j.name);
    if (j.kind == JointKind::Rotation && j.dof() > 1) {
      int free = 0;
      for (bool f : j.free) free += f;
      if (free != j.dof()) throw std::invalid_argument("joint " + j.name + ": free angles do not match its DoF");
    }
    j.offset = dof_;
    for (const std::string& c : j.components) {
      if (!seen_components.insert(c).second) throw std::invalid_argument("duplicate component " + c);
      component_names_.push_back(c);
      component_kinds_.push_back(j.kind);
    }
    dof_ += j.dof();
  }
}

const JointSpec* JointLayout::find(const std::string& joint_name) const {
  for (const JointSpec& j : joints_)
    if (j.name == joint_name) return &j;
  return nullptr;
}

const JointSpec& JointLayout::at(const std::string& joint_name) const {
  if (const JointSpec* j = find(joint_name)) return *j;
  throw InputError("unknown joint '" + joint_name + "' in layout " + name_);
}

int JointLayout::componentIndex(const std::string& component) const {
  for (size_t i = 0; i < component_names_.size(); ++i)
    if (component_names_[i] == component) return static_cast<int>(i);
  return -1;
}

namespace {

JointSpec translation(std::string name, std::string long_name, const std::string& prefix) {
  return {std::move(name), std::move(long_name), JointKind::Translation, kXZY, {true, true, true},
          {prefix + "tx_joint", prefix + "ty_joint", prefix + "tz_joint"}};
}

// A joint in the X'Z'Y' convention with the given free angles; components are named after the
// KIT joint and the axis of each free angle (x for α, z for β, y for γ).
JointSpec ball(std::string name, std::string long_name, const std::string& kit, std::array<bool, 3> free = {true, true, true}) {
  JointSpec j{std::move(name), std::move(long_name), JointKind::Rotation, kXZY, free, {}};
  const char* axes = "xzy";
  for (int i = 0; i < 3; ++i)
    if (free[i]) j.components.push_back(kit + axes[i] + "_joint");
  return j;
}

}  // namespace

const LayoutPtr& mmmLayout() {
  static const LayoutPtr layout = std::make_shared<const JointLayout>(
      "mmm", std::vector<JointSpec>{
                 translation("tRT", "HumanoidRoot translation", "RT"),
                 ball("RT", "HumanoidRoot rotation", "RT"),
                 ball("SB", "skullbase", "BUN"),
                 ball("VC7", "vc7", "BLN"),
                 ball("P", "pelvis", "BP"),
                 ball("VT6", "vt6", "BT"),
                 ball("LSC", "l_sternoclavicular", "LSC"),
                 ball("LS", "l_shoulder", "LS"),
                 ball("LE", "l_elbow", "LE", {true, true, false}),
                 ball("LW", "l_wrist", "LW", {true, false, true}),
                 ball("RSC", "r_sternoclavicular", "RSC"),
                 ball("RS", "r_shoulder", "RS"),
                 ball("RE", "r_elbow", "RE", {true, true, false}),
                 ball("RW", "r_wrist", "RW", {true, false, true}),
                 ball("LH", "l_hip", "LH"),
                 ball("LK", "l_knee", "LK", {true, false, false}),
                 ball("LA", "l_ankle", "LA"),
                 ball("RH", "r_hip", "RH"),
                 ball("RK", "r_knee", "RK", {true, false, false}),
                 ball("RA", "r_ankle", "RA"),
             });
  return layout;
}

const LayoutPtr& hmcLayout() {
  static const LayoutPtr layout = std::make_shared<const JointLayout>(
      "hmc", std::vector<JointSpec>{
                 translation("tBT", "base translation", "BT"),
                 ball("BT", "base rotation", "BT"),
                 ball("LS", "l_shoulder", "LS"),
                 ball("LE", "l_elbow", "LE", {true, false, false}),
                 ball("RS", "r_shoulder", "RS"),
                 ball("RE", "r_elbow", "RE", {true, false, false}),
             });
  return layout;
}

LayoutPtr hingeLayout(std::string name, const std::vector<std::string>& joint_names,
                      const std::vector<JointKind>& kinds) {
  if (kinds.size() != joint_names.size()) throw std::invalid_argument("hingeLayout: one kind per joint");
  std::vector<JointSpec> joints;
  for (size_t i = 0; i < joint_names.size(); ++i)
    joints.push_back({joint_names[i], joint_names[i], kinds[i], kXZY, {true, false, false}, {joint_names[i]}});
  return std::make_shared<const JointLayout>(std::move(name), std::move(joints));
}

}  // namespace mmmsim

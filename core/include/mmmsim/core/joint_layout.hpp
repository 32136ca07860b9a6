#pragma once
// A joint layout names the numbers of a configuration vector: which joint each number belongs
// to, what it measures and its place. One type serves the MMM (52), the HMC (14), ARMAR-III and
// any other model, so that one reader, writer and converter framework handles them all.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim {

enum class JointKind {
  Translation,  ///< values in millimetres in files (metres only inside MuJoCo)
  Rotation,     ///< values in radians
};

struct JointSpec {
  std::string name;       ///< short name used in the seed's vector, e.g. "LS", "tRT", "Shoulder 1 L"
  std::string long_name;  ///< descriptive name, e.g. "l_shoulder"
  JointKind kind = JointKind::Rotation;
  /// For multi-DoF rotations: the Euler sequence and which of its three angles are free.
  /// A 1-DoF hinge uses free = {true, false, false}.
  EulerSequence sequence = kXZY;
  std::array<bool, 3> free{true, false, false};
  /// One name per DoF: the MJCF joint that carries it (e.g. "LSx_joint").
  std::vector<std::string> components;
  int offset = 0;  ///< index of its first DoF in the vector (filled by JointLayout)

  int dof() const { return static_cast<int>(components.size()); }
};

class JointLayout {
 public:
  /// Computes offsets; throws std::invalid_argument on duplicate names or DoF/free mismatch.
  JointLayout(std::string name, std::vector<JointSpec> joints);

  const std::string& name() const { return name_; }
  int dof() const { return dof_; }
  const std::vector<JointSpec>& joints() const { return joints_; }
  /// The joint with this name; nullptr when there is none.
  const JointSpec* find(const std::string& joint_name) const;
  /// Like find, but throws InputError naming the layout when the joint is unknown.
  const JointSpec& at(const std::string& joint_name) const;
  /// MJCF joint name of vector entry i.
  const std::string& componentName(int i) const { return component_names_.at(i); }
  const std::vector<std::string>& componentNames() const { return component_names_; }
  /// Vector index of the entry carried by this MJCF joint name, or −1.
  int componentIndex(const std::string& component) const;
  JointKind componentKind(int i) const { return component_kinds_.at(i); }

 private:
  std::string name_;
  std::vector<JointSpec> joints_;
  std::vector<std::string> component_names_;
  std::vector<JointKind> component_kinds_;
  int dof_ = 0;
};

using LayoutPtr = std::shared_ptr<const JointLayout>;

/// The 52-DoF MMM layout of SPEC §2, in the seed's vector order.
const LayoutPtr& mmmLayout();
/// The 14-DoF upper-body layout of the seed's markerless tracker: (tBT θBT θLS θLE θRS θRE).
const LayoutPtr& hmcLayout();
/// A layout of single-DoF joints, one per name (e.g. a robot in MJCF qpos order). The kinds
/// say which are translations (mm) and which rotations (rad).
LayoutPtr hingeLayout(std::string name, const std::vector<std::string>& joint_names,
                      const std::vector<JointKind>& kinds);

}  // namespace mmmsim

#include "mmmsim/converters/kit_mmm.hpp"

#include <algorithm>

#include "mmmsim/converters/kit_root_rotation.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/joint_layout.hpp"

namespace mmmsim::converters {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

// Index of the first body component (after tRT and the root rotation) in the MMM vector.
constexpr int kFirstBodyComponent = 6;

}  // namespace

KitImport kitToMmm(const KitMotion& kit) {
  const LayoutPtr& layout = mmmLayout();
  KitImport out;
  out.name = kit.name;
  out.height_m = kit.height_m;
  out.mass_kg = kit.mass_kg;
  const int n = kit.frameCount();
  out.motion = Motion(layout, n);
  // column in the KIT joint vector → index in the MMM vector (or −1: dropped)
  std::vector<int> target(kit.jointCount(), -1);
  std::vector<bool> present(layout->dof(), false);
  for (int j = 0; j < kit.jointCount(); ++j) {
    const int i = layout->componentIndex(kit.joint_order[j]);
    if (i >= kFirstBodyComponent) {
      target[j] = i;
      present[i] = true;
    } else {
      out.dropped_joints.push_back(kit.joint_order[j]);
    }
  }
  for (int i = kFirstBodyComponent; i < layout->dof(); ++i)
    if (!present[i]) out.missing_joints.push_back(layout->componentName(i));
  Eigen::Vector3d hint = Eigen::Vector3d::Zero();
  for (int f = 0; f < n; ++f) {
    out.motion.timestamps_ms[f] = kit.timesteps_s[f] * 1000.0;
    for (int c = 0; c < 3; ++c) out.motion.frames(f, c) = kit.root_position_mm(f, c);
    const Eigen::Vector3d rpy = kit.root_rotation_rad.row(f).transpose();
    hint = mmmRootAnglesFromKit(rpy, hint);
    for (int c = 0; c < 3; ++c) out.motion.frames(f, 3 + c) = hint[c];
    for (int j = 0; j < kit.jointCount(); ++j)
      if (target[j] >= 0) out.motion.frames(f, target[j]) = kit.joint_position_rad(f, j);
  }
  if (!out.dropped_joints.empty())
    out.warnings.push_back("KIT joints without an MMM counterpart dropped: " + joined(out.dropped_joints));
  if (!out.missing_joints.empty())
    out.warnings.push_back("MMM joints not in the KIT file, set to 0: " + joined(out.missing_joints));
  if (!kit.other_motions.empty())
    out.warnings.push_back("the file holds further motions, not read: " + joined(kit.other_motions));
  return out;
}

KitImport readKitAsMmm(const std::filesystem::path& path, const std::string& motion_name) {
  return kitToMmm(readKitXml(path, motion_name));
}

KitMotion mmmToKit(const Motion& motion, const KitExportOptions& options) {
  const LayoutPtr& layout = mmmLayout();
  if (!motion.layout || motion.layout->name() != layout->name() || motion.dof() != layout->dof())
    throw InputError("KIT XML writer: expected a motion in the mmm layout (52 DoF), got " +
                     (motion.layout ? motion.layout->name() : std::string("no layout")));
  KitMotion kit;
  kit.name = options.name;
  kit.model_file = options.model_file;
  kit.processor_type = "Winter";
  kit.height_m = options.height_m;
  kit.mass_kg = options.mass_kg;
  std::vector<int> source;  // MMM index per KIT column
  for (int i = kFirstBodyComponent; i < layout->dof(); ++i) source.push_back(i);
  std::sort(source.begin(), source.end(), [&](int a, int b) { return layout->componentName(a) < layout->componentName(b); });
  for (int i : source) kit.joint_order.push_back(layout->componentName(i));
  const int n = motion.frameCount(), j = kit.jointCount();
  kit.timesteps_s.resize(n);
  kit.root_position_mm.resize(n, 3);
  kit.root_rotation_rad.resize(n, 3);
  kit.joint_position_rad.resize(n, j);
  if (options.write_zero_velocity_acceleration) {
    kit.joint_velocity = FrameMatrix::Zero(n, j);
    kit.joint_acceleration = FrameMatrix::Zero(n, j);
  }
  Eigen::Vector3d hint = Eigen::Vector3d::Zero();
  for (int f = 0; f < n; ++f) {
    kit.timesteps_s[f] = motion.timestamps_ms[f] / 1000.0;
    for (int c = 0; c < 3; ++c) kit.root_position_mm(f, c) = motion.frames(f, c);
    hint = kitRootRotationFromMmm(Eigen::Vector3d(motion.frames(f, 3), motion.frames(f, 4), motion.frames(f, 5)), hint);
    for (int c = 0; c < 3; ++c) kit.root_rotation_rad(f, c) = hint[c];
    for (int k = 0; k < j; ++k) kit.joint_position_rad(f, k) = motion.frames(f, source[k]);
  }
  return kit;
}

void writeMmmAsKit(const std::filesystem::path& path, const Motion& motion, const KitExportOptions& options) {
  writeKitXml(path, mmmToKit(motion, options));
}

}  // namespace mmmsim::converters

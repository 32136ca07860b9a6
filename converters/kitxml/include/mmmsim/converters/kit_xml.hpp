#pragma once
// The KIT MMM XML motion format, legacy version (KIT Whole-Body Human Motion Database, KIT-ML):
// <MMM><Motion name=…> with <Model><File>, <ModelProcessorConfig type=…><Height>(m)<Mass>(kg),
// <JointOrder><Joint name=…/>…, <MotionFrames><MotionFrame> holding <Timestep> (s),
// <RootPosition> (3, mm), <RootRotation> (3, rad, KIT's roll-pitch-yaw — kit_root_rotation.hpp),
// <JointPosition> (one per joint, rad), optional <JointVelocity>, <JointAcceleration>.
//
// KitMotion keeps every number exactly as the file has it, in the file's joint order (including
// joints the MMM does not have), so read → write → read is bit-identical. kit_mmm.hpp maps it to
// and from the 52-DoF MMM Motion.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

/// One <Motion> of a KIT legacy MMM XML file, with the file's own numbers and units.
struct KitMotion {
  std::string name;                ///< <Motion name='…'>
  std::string model_file;          ///< <Model><File>…</File>, e.g. "mmm.xml"; empty when absent
  std::string processor_type;      ///< <ModelProcessorConfig type='…'>, e.g. "Winter"; empty when absent
  std::optional<double> height_m;  ///< <ModelProcessorConfig><Height>, metres
  std::optional<double> mass_kg;   ///< <ModelProcessorConfig><Mass>, kilograms
  std::vector<std::string> comments;     ///< the <Comments><text> entries, in order
  std::vector<std::string> joint_order;  ///< <JointOrder> names, e.g. "BLNx_joint"
  std::vector<double> timesteps_s;       ///< <Timestep> per frame, seconds, strictly increasing
  FrameMatrix root_position_mm;          ///< frames × 3, millimetres, world frame
  FrameMatrix root_rotation_rad;         ///< frames × 3, KIT roll-pitch-yaw (kit_root_rotation.hpp)
  FrameMatrix joint_position_rad;        ///< frames × joint_order.size(), radians
  FrameMatrix joint_velocity;            ///< frames × joints (rad/s), or 0 rows when the file has none
  FrameMatrix joint_acceleration;        ///< frames × joints (rad/s²), or 0 rows when the file has none
  /// Names of the other <Motion> elements of the file (not read); empty for a one-motion file.
  std::vector<std::string> other_motions;

  int frameCount() const { return static_cast<int>(timesteps_s.size()); }
  int jointCount() const { return static_cast<int>(joint_order.size()); }
};

/// Parses a KIT legacy MMM XML document. `motion_name` selects a <Motion> by its name attribute;
/// empty selects the first one (the others are listed in other_motions). Throws InputError
/// "source:line: message" on malformed XML, a missing element, a wrong number count, a
/// non-numeric/NaN/Inf value, non-increasing timesteps, an unknown or repeated joint name.
KitMotion parseKitXml(std::string_view text, const std::string& source, const std::string& motion_name = "");
KitMotion readKitXml(const std::filesystem::path& path, const std::string& motion_name = "");

/// The document in KIT's own layout (tabs, single-quoted attributes), every number in its shortest
/// round-trip form. Throws InputError when a value is not finite or the sizes are inconsistent.
std::string formatKitXml(const KitMotion& motion);
/// Writes formatKitXml atomically (temporary file + rename).
void writeKitXml(const std::filesystem::path& path, const KitMotion& motion);

/// True when `name` is a revolute joint of KIT's MMM reference model (mmm.xml): the 52-DoF body
/// joints incl. sternoclavicular, LFx/RFx, LMrot/RMrot, the eyes and the 2 × 22 finger joints.
bool isKitModelJoint(std::string_view name);

}  // namespace mmmsim::converters

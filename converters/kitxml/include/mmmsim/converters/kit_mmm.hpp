#pragma once
// KIT legacy MMM XML ↔ the 52-DoF MMM Motion (core's mmmLayout()).
//
// KIT joint names are the MMM's component names (BLNx_joint …), so joint values map by name.
// Units: RootPosition mm → tRT mm; joint angles rad → rad; Timestep s → timestamps in ms.
// The root rotation is re-expressed from KIT's roll-pitch-yaw in X'Z'Y' (kit_root_rotation.hpp).
// KIT joints the MMM lacks (LFx/RFx toes, LMrot/RMrot, eyes, fingers) are dropped and listed;
// MMM components the file lacks (the sternoclavicular joints in KIT-ML) are 0 and listed.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/converters/kit_xml.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

/// A KIT motion as an MMM motion, with what did not map.
struct KitImport {
  Motion motion;                             ///< mmmLayout(); mm, rad, ms
  std::optional<double> height_m, mass_kg;   ///< from <ModelProcessorConfig>
  std::string name;                          ///< <Motion name=…>
  std::vector<std::string> dropped_joints;   ///< KIT joints with no MMM counterpart, file order
  std::vector<std::string> missing_joints;   ///< MMM components not in the file, set to 0
  std::vector<std::string> warnings;         ///< one line per thing the caller should tell the user
};

KitImport kitToMmm(const KitMotion& kit);
/// readKitXml + kitToMmm.
KitImport readKitAsMmm(const std::filesystem::path& path, const std::string& motion_name = "");

struct KitExportOptions {
  std::string name = "mmmsim";        ///< <Motion name=…>
  std::string model_file = "mmm.xml"; ///< <Model><File>
  double height_m = kDefaultBodyHeight_m;             ///< <ModelProcessorConfig type='Winter'><Height>
  double mass_kg = 70.0;              ///< <Mass>
  /// KIT-ML files carry all-zero JointVelocity/JointAcceleration; write them so KIT tools that
  /// expect them find them.
  bool write_zero_velocity_acceleration = true;
};

/// An MMM motion as a KIT motion: joint order = the 46 body components of the MMM (incl. the
/// sternoclavicular joints, which KIT's mmm.xml has), root rotation as KIT roll-pitch-yaw chosen
/// continuous from frame to frame. Throws InputError when the motion is not in the MMM layout.
KitMotion mmmToKit(const Motion& motion, const KitExportOptions& options = {});
/// mmmToKit + writeKitXml (atomic).
void writeMmmAsKit(const std::filesystem::path& path, const Motion& motion, const KitExportOptions& options = {});

}  // namespace mmmsim::converters

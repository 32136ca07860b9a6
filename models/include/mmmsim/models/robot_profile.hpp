#pragma once
// An editable robot profile (JSON): per-joint velocity, acceleration and optional torque limits,
// an optional position-limit override and margin, so a user can tighten a robot's limits without
// regenerating its model. Format (all keys optional except "robot" and "joints"):
//   { "robot": "armar3",
//     "defaults": { "velocity_limit": 1.0, "acceleration_limit": 10.0, "position_margin": 0.005 },
//     "joints": { "Hip Pitch": { "velocity_limit": 1.0, "acceleration_limit": 10.0,
//                                "torque_limit": 50.0, "range": [-0.785, 0.785] }, ... } }
// Units: rad, rad/s, rad/s², N·m for hinges; m, m/s, m/s², N for slides (MJCF units).
// Joints may be named by their MJCF name or by their original (e.g. Simox) name.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

struct JointLimits {
  std::optional<double> velocity_limit, acceleration_limit, torque_limit, position_margin;
  std::optional<double> range_lo, range_hi;
};

struct RobotProfile {
  std::string robot;
  JointLimits defaults;
  std::map<std::string, JointLimits> joints;  ///< keyed by the name used in the file
  std::string source;                         ///< file name, for messages

  /// Parses JSON text; throws InputError ("file: message") on malformed JSON, unknown keys,
  /// non-numeric or negative limits, or lo > hi.
  static RobotProfile parse(const std::string& json_text, const std::string& source_name);
  static RobotProfile load(const std::filesystem::path& path);

  /// The profile's values for one joint (defaults merged with its own entry).
  JointLimits limitsFor(const std::string& mjcf_joint_name, const std::string& other_name = {}) const;

  /// Applies the profile to a description: velocity/acceleration/torque limits and ranges.
  /// `alias` maps an alternative name (e.g. Simox) to the MJCF joint name. Throws InputError
  /// naming the file and the joint for every joint of the profile that the model does not have.
  ModelDescription apply(const ModelDescription& description,
                         const std::map<std::string, std::string>& alias = {}) const;
};

/// The armar3 profile shipped in models/profiles/armar3.json (embedded at build time).
const std::string& armar3ProfileJson();
/// armar3ProfileJson() parsed (source "models/profiles/armar3.json").
const RobotProfile& armar3DefaultProfile();
/// A profile shipped in models/profiles/ by name ("armar3"); nullopt when there is none.
std::optional<RobotProfile> builtinRobotProfile(const std::string& name);

}  // namespace mmmsim::models

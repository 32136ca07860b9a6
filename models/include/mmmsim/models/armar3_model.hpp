#pragma once
// ARMAR-III from the Simox model (kinematics_facts §1) as a ModelDescription: platform x, y
// (slides) and yaw, hip 3, neck 4, eyes 3 (common tilt "Cameras", independent pans), arms 2 × 7,
// hands as fixed bodies with TCP sites, two eye cameras. nq = 27.
//
// Names: Simox names made MJCF-safe by replacing every character outside [A-Za-z0-9_] with '_'
// ("Hip Pitch" → "Hip_Pitch", "Shoulder 1 L" → "Shoulder_1_L"); names already safe stay
// ("Neck_1_Pitch", "Eye_Left", "X_Platform"). Joint and body share the name.
#include <map>
#include <string>
#include <vector>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/model_description.hpp"
#include "mmmsim/models/robot_profile.hpp"

namespace mmmsim::models {

struct Armar3Params {
  double fovy_deg = 48.5;     ///< vertical field of view of both eye cameras [deg]
  int image_width_px = 640;   ///< intended image size (metadata for renderers)
  int image_height_px = 480;
  /// Add the generated allowed-collision list (<contact><exclude>) to the model.
  bool allowed_collisions = true;
  AcmOptions acm;  ///< sampling options of that list
  /// Where the joints' velocity and acceleration limits come from; nullptr = armar3DefaultProfile().
  const RobotProfile* profile = nullptr;
};

ModelDescription buildArmar3(const Armar3Params& params = {});

/// The armar3 joint layout = the MJCF qpos order (27 entries). X_Platform and Y_Platform are
/// Translation (mm in files), all others Rotation (rad). Component names = MJCF joint names.
const LayoutPtr& armar3Layout();

/// The Simox joint names in qpos order ("X_Platform", ..., "Hip Pitch", ..., "Wrist 2 R").
const std::vector<std::string>& armar3SimoxJointNames();

/// Simox joint name → MJCF joint name, for the 27 joints (for RobotProfile::apply).
const std::map<std::string, std::string>& armar3JointAliases();

/// MJCF joint name → Simox joint name: the reverse of armar3JointAliases() (for profile lookups
/// by a model joint, validate::Robot::alias).
const std::map<std::string, std::string>& armar3SimoxNameOfJoint();

/// '_' for every character outside [A-Za-z0-9_].
std::string mjcfSafeName(const std::string& name);

}  // namespace mmmsim::models

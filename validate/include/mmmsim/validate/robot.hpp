#pragma once
// The robots `mmmsim check` knows, ready for checking: the compiled model (with its
// allowed-collision list as <contact><exclude>), its joint layout and its default robot profile.
// Also: limits from a description or model plus a profile, and models given only as an MJCF file.
// Bringing an MMM motion onto a robot is the caller's job (converters/robot_motion.hpp): the
// safety gate does not depend on the converters it checks.
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/models/model_description.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/models/robot_profile.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/validate/ground.hpp"
#include "mmmsim/validate/limits.hpp"
#include "mmmsim/validate/trajectory.hpp"

namespace mmmsim::validate {

struct Robot {
  std::string name;                                     ///< "armar3", or the MJCF file's model name
  sim::Model model;                                     ///< compiled, immutable, shareable
  LayoutPtr layout;                                     ///< the layout of its trajectories
  std::optional<models::ModelDescription> description;  ///< with the allowed-collision excludes (generated robots)
  std::optional<models::RobotProfile> default_profile;  ///< used when no --profile is given
  std::map<std::string, std::string> alias;             ///< MJCF joint name → original (e.g. Simox) name
  std::optional<models::RobotDefinition> definition;    ///< its definition (models/robots/*.json; none for --model FILE)
  std::optional<GroundSetup> ground;                    ///< feet and floor: the ground checks run
};

/// ARMAR-III from its definition models/robots/armar3.json: buildArmar3() with its allowed-collision
/// list (seeded, memoised by models), the shipped profile models/profiles/armar3.json, Simox aliases,
/// armar3Layout(), no ground. Thread-safe; the same object every call.
std::shared_ptr<const Robot> armar3Robot();

/// A robot by name ("armar3"); throws UsageError for any other name.
std::shared_ptr<const Robot> robotByName(const std::string& name);

/// A robot from its definition. Generated (mjcf.source "generated"; `mjcf` must be empty, else
/// UsageError): the model models::buildModelByName builds (with its allowed-collision list when
/// collision_pairs is "generated"), its own layout and aliases, the definition's profile.
/// Otherwise with the user's MJCF (`mjcf`, e.g. G1's scene.xml): the MJCF
/// compiled with its floating base as six joints (models/mjcf_floating_base.hpp), the layout
/// = those joints in qpos order (base_x … base_roll first), the ground setup when the definition
/// has feet and a floor; torque limits come from the actuators' forcerange (robotLimits). Throws
/// InputError naming the definition or the MJCF file for a name the model lacks, a floating-base
/// joint that is not a free joint, or a model MuJoCo rejects.
std::shared_ptr<const Robot> robotFromDefinition(const models::RobotDefinition& definition, const std::filesystem::path& mjcf);

/// The robot `mmmsim check --robot NAME [--robot-mjcf PATH]` means: a shipped robot definition
/// ("armar3": armar3Robot(), "g1", …) or a definition .json file; a user MJCF needs
/// robot_mjcf (UsageError naming what it wants), a generated one refuses it. The CLI and the Python module share it.
std::shared_ptr<const Robot> robotByNameAndMjcf(const std::string& robot, const std::string& robot_mjcf);

/// Any MJCF file: its hinge and slide joints in qpos order are the layout (layoutOfModel);
/// position limits from the file, no profile. Throws InputError when MuJoCo rejects the file.
std::shared_ptr<const Robot> robotFromMjcfFile(const std::filesystem::path& path);

/// Limits for the trajectory's joints: ranges of the compiled model; velocity, acceleration and
/// torque limits and ranges of the description (when the robot has one); torque limits from the
/// forcerange of each joint's actuators (robots with a definition: |force| · |gear|, the largest
/// when several drive one joint); then the profile
/// (when given: `profile`, else the robot's default), joint by joint (MJCF name or alias).
/// Throws InputError naming the profile file when it names a joint the robot does not have.
Limits robotLimits(const Robot& robot, const Trajectory& trajectory, const models::RobotProfile* profile = nullptr);

}  // namespace mmmsim::validate

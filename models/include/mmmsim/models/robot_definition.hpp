#pragma once
// A robot definition (JSON, one per robot: models/robots/<name>.json): what mmmsim needs to know
// about a robot — where the MJCF comes from (the user's, or one mmmsim generates), its world frame,
// its floating base, its feet and floor (for the ground checks), its profile and collision rule,
// and which robot bodies carry the MMM's segments (for retargeting, with the retargeting's weights). Plain data, validated on parse; names are checked against the
// compiled model later (validate::robotFromDefinition), where the model is known.
// Format and defaults: models/README.md ("Robot definitions").
#include <Eigen/Core>
#include <array>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace mmmsim::models {

/// One foot: the body it is, the site whose horizontal motion is the foot's slip, and the
/// collision geoms whose lowest point is the foot's height above the floor.
struct FootDefinition {
  std::string name;                ///< "left", "right", …
  std::string body, site;          ///< MJCF names
  std::vector<std::string> geoms;  ///< MJCF collision geom names (at least one)
};

/// Thresholds of GROUND_PENETRATION, FLOATING and FOOT_SKATING, in file units (mm, ms, mm/s).
/// Defaults and their reasons: models/README.md.
struct GroundThresholds {
  double penetration_mm = 5.0;               ///< GROUND_PENETRATION: a geom's lowest point more than this below the floor
  double floating_height_mm = 50.0;          ///< FLOATING: every foot higher than this above the floor …
  double floating_duration_ms = 500.0;       ///< … for longer than this
  double stance_height_mm = 20.0;            ///< FOOT_SKATING: a foot this close to the floor …
  double stance_vertical_speed_mm_s = 100.0;  ///< … and slower than this vertically is in stance
  double slip_speed_mm_s = 20.0;             ///< a stance foot faster than this horizontally is sliding
  double slip_mm = 20.0;                     ///< FOOT_SKATING when one slide moves the foot farther than this
};

/// Thresholds of the dynamics checks of a legged robot (BALANCE; `check --dynamics`), in file
/// units. Defaults and their reasons: models/README.md and validate/README.md.
struct DynamicsThresholds {
  double cop_margin_mm = 10.0;           ///< BALANCE: the centre of pressure at least this far inside the support polygon
  double flight_force_fraction = 0.05;  ///< a needed contact wrench below this fraction of the robot's weight counts as none (flight)
};

/// The segment of the MMM a robot body corresponds to (e.g. "upper_arm_left": MMM body LS →
/// G1 left_shoulder_yaw_link), with an optional landmark site on the robot body.
struct SegmentCorrespondence {
  std::string mmm_body, robot_body, robot_site;  ///< robot_site may be empty
  double weight = 1.0;  ///< multiplies the orientation weight of this segment (e.g. a segment the robot can follow only in part)
};

struct RobotDefinition {
  std::string robot;   ///< the name `--robot` takes
  std::string source;  ///< file name, for messages
  /// "user": the MJCF is given with --robot-mjcf PATH (mjcf_hint says which file); "generated":
  /// mmmsim builds it (mjcf_model: "armar3", "mmm" or "hmc", models::buildModelByName).
  std::string mjcf_source = "user", mjcf_hint, mjcf_model;
  bool generated() const { return mjcf_source == "generated"; }
  /// The default robot profile: a shipped one by name ("armar3": models/profiles/armar3.json),
  /// or a .json file (relative to the definition file). Empty: none.
  std::string profile;
  /// The robot's world axes in its own MJCF: forward, left, up, each "+x", "-y", … (a right-handed
  /// set). R_mmm_robot() turns a vector of the robot's world into the MMM's (x right, y forward, z up).
  std::array<std::string, 3> world_forward_left_up{"+y", "-x", "+z"};
  Eigen::Matrix3d R_mmm_robot() const;
  /// The free joint that carries the base, or empty for a fixed-base robot. Its 7 qpos become 6
  /// layout columns (floatingBaseColumns()).
  std::string floating_base_joint;
  /// "model": the MJCF's own contact pairs and contype/conaffinity filter (G1's <pair>s);
  /// "generated": the generated model's allowed-collision list (models/allowed_collisions.hpp).
  std::string collision_pairs = "model";
  std::string floor_geom;              ///< empty: no floor, no ground checks
  std::vector<FootDefinition> feet;    ///< empty: no ground checks
  GroundThresholds ground;
  DynamicsThresholds dynamics;  ///< "dynamics" block; used only with `check --dynamics`
  std::map<std::string, SegmentCorrespondence> segments;  ///< keyed by segment name ("pelvis", "hand_left", …)
  /// The robot pose the MMM zero pose corresponds to in retargeting (joint → rad, or mm for a
  /// slide); joints not named are 0. Empty: the robot's zero pose.
  std::map<std::string, double> retarget_reference;
  /// Options of the generic retargeting for this robot (retargetOptionKeys(): "landmark_weight" →
  /// 0.5, …); keys not named keep the converter's defaults.
  std::map<std::string, double> retarget_options;

  /// The ground checks apply: the definition has a floor and at least one foot.
  bool hasGround() const { return !floor_geom.empty() && !feet.empty(); }

  /// Parses JSON text; throws InputError("<source>: <what and where>") for malformed JSON,
  /// unknown keys, missing required keys, wrong types, negative thresholds, or a world frame that
  /// is not a right-handed set of axes.
  static RobotDefinition parse(const std::string& json_text, const std::string& source_name);
  /// Reads and parses a file (InputError naming the file when it cannot be read).
  static RobotDefinition load(const std::filesystem::path& path);
};

/// The six layout columns of a floating base in order: base_x, base_y, base_z (translations, mm in
/// files), base_yaw, base_pitch, base_roll (rotations, rad): R_world_base = Rz(yaw)·Ry(pitch)·Rx(roll).
const std::array<std::string, 6>& floatingBaseColumns();

/// The keys a definition's `retarget_options` may set (converters::RobotRetargetOptions' fields of
/// the same names): weights, limit_margin, max_iterations.
const std::vector<std::string>& retargetOptionKeys();

/// Definitions shipped with mmmsim (models/robots/*.json, embedded at build time), by file name:
/// "armar3", "g1", …
std::vector<std::string> builtinRobotDefinitionNames();
/// A shipped definition by name; nullopt when there is none.
std::optional<RobotDefinition> builtinRobotDefinition(const std::string& name);

/// `robot` (a --robot / --to value) names a robot definition: a shipped one's name or a .json file.
bool namesRobotDefinition(const std::string& robot);

}  // namespace mmmsim::models

#pragma once
// A stereo scenario (SPEC §7): one small JSON file in scenarios/stereo/ that says who moves how
// (subject height, clothing, placement, an MMM motion), which stereo cameras look at them
// (ARMAR-III's eyes at a robot pose, or a free rig), and the scene (background, floor, light,
// image noise). The format is documented in scenarios/stereo/README.md.
#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::render {

/// Clothing and skin colours (linear RGB in [0, 1]).
struct Appearance {
  Eigen::Vector3d skin_rgb{0.87, 0.67, 0.55};
  Eigen::Vector3d shirt_rgb{0.20, 0.35, 0.70};
  Eigen::Vector3d trousers_rgb{0.15, 0.15, 0.20};
  Eigen::Vector3d shoes_rgb{0.10, 0.08, 0.06};
  bool short_sleeves = false;   ///< forearms in skin colour
  /// "none", "checker" (large checks) or "speckle" (random dots): a texture on the shirt
  /// (modulates shirt_rgb).
  std::string shirt_texture = "none";
};

struct Subject {
  double height_m = kDefaultBodyHeight_m;
  double mass_kg = 70;
  /// Where the subject's own frame (origin on the floor below the hip centre, +y = facing
  /// direction) is in the world: position on the floor (m) and heading (deg, about +z; 180 =
  /// facing −y, i.e. looking at a robot at the origin).
  double x_m = 0, y_m = 2.0, yaw_deg = 180;
  Appearance appearance;
};

/// Which stereo cameras render the images.
struct CameraSetup {
  enum class Rig { Armar3, Free };
  Rig rig = Rig::Armar3;
  double fovy_deg = 48.5;  ///< vertical field of view of both cameras
  int width = 640, height = 480;
  // Armar3: the robot's platform pose and any joint values (MJCF or Simox names, rad / mm).
  double robot_x_m = 0, robot_y_m = 0, robot_yaw_deg = 0;
  std::map<std::string, double> robot_joints;
  // Free: a parallel pair, left camera at position_m looking at look_at_m, up = +z, right camera
  // baseline_m along the left camera's +x.
  Eigen::Vector3d position_m{0, 0, 1.6};
  Eigen::Vector3d look_at_m{0, 2, 1.2};
  double baseline_m = 0.093;
};

struct SceneLook {
  Eigen::Vector3d background_rgb{0.55, 0.60, 0.65};  ///< the backdrop wall behind the subject
  double backdrop_distance_m = 1.5;                   ///< behind the subject (0 = no wall)
  Eigen::Vector3d floor_rgb1{0.45, 0.42, 0.38}, floor_rgb2{0.35, 0.33, 0.30};  ///< checker squares
  double ambient = 0.25;   ///< ambient light (grey level)
  double diffuse = 0.65;   ///< directional light strength
  Eigen::Vector3d light_direction{0.3, 0.6, -1.0};  ///< world direction the light travels
  double headlight = 0.15; ///< diffuse strength of MuJoCo's camera headlight
  bool shadows = false;
  double noise_sigma = 0;  ///< Gaussian image noise, 8-bit grey levels
};

struct StereoScenario {
  std::string name;
  std::string description;
  std::filesystem::path source;  ///< the file it was read from
  Subject subject;
  CameraSetup cameras;
  SceneLook scene;
  /// The MMM motion in the subject's own frame (mm, rad; seed vector order).
  Motion motion;
  double rate_hz = 30;  ///< frame rate of the rendered sequence
  int frames = 0;       ///< frame count of the sequence (all of the motion when 0 in the file)
};

/// A motion file a scenario names, read as an MMM motion, with the height of the person it was
/// captured on when the format records it (KIT XML, BVH through its mapping).
struct MotionFileContent {
  Motion mmm;
  std::optional<double> height_m;
};
/// Reads the motion file of a scenario. sim/render reads only the seed's text format itself
/// (`readMmmTextMotion`); the CLI passes one that reads every format (converters/motion_io).
using MotionFileReader = std::function<MotionFileContent(const std::filesystem::path&)>;
MotionFileContent readMmmTextMotion(const std::filesystem::path& path);

/// Reads and validates a scenario; relative motion-file paths are relative to the scenario file.
/// Throws InputError "file: where: what" (JSON syntax errors with line and column).
StereoScenario loadStereoScenario(const std::filesystem::path& path, const MotionFileReader& read_motion = readMmmTextMotion);
StereoScenario parseStereoScenario(const std::string& json_text, const std::string& source_name,
                                   const std::filesystem::path& base_dir,
                                   const MotionFileReader& read_motion = readMmmTextMotion);

/// The subject's motion in the world frame, sampled at the scenario's frame rate: root position
/// and orientation moved by the placement (x_m, y_m, yaw_deg); root angles kept continuous.
Motion worldMotion(const StereoScenario& scenario);

}  // namespace mmmsim::render

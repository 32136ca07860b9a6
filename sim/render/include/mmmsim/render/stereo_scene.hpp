#pragma once
// One MuJoCo model with the MMM human (clothing and skin colours) and the stereo cameras:
// ARMAR-III with its two eye cameras, or a free rig of two cameras. Built like the other models:
// the descriptions of models::buildMmm / models::buildArmar3 are composed into one
// ModelDescription, written by the one MJCF writer, dressed with floor, backdrop and lights
// (scene_decoration.hpp) and compiled into a sim::Model.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mmmsim/render/stereo_scenario.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/sim/qpos_map.hpp"

namespace mmmsim::render {

/// The ground-truth points of SPEC §7 (head, shoulders, elbows, wrists, hands), in this order.
enum class GtPoint { Head, LeftShoulder, RightShoulder, LeftElbow, RightElbow, LeftWrist, RightWrist, LeftHand, RightHand };
inline constexpr int kGtPointCount = 9;
/// "head", "left_shoulder", …, "right_hand".
const char* gtPointName(int point);

struct StereoSceneOptions {
  /// Adds a small sphere at every ground-truth point (visual group kMarkerGroup, hidden in normal
  /// renders); tests render only that group to measure where the points land in the image.
  bool ground_truth_markers = false;
  double marker_radius_m = 0.012;
};

/// The visual group of the ground-truth marker spheres.
inline constexpr int kMarkerGroup = 5;
/// Groups drawn in normal renders: collision shapes (0), visual shapes (1), world dressing (2).
inline const std::vector<int> kSceneGroups = {0, 1, 2};

struct StereoScene {
  StereoScene(std::string mjcf_text, sim::Model compiled) : mjcf(std::move(mjcf_text)), model(std::move(compiled)) {}

  std::string mjcf;          ///< the compiled MJCF text (written next to the images)
  sim::Model model;
  int left_camera = -1;      ///< mjModel camera ids
  int right_camera = -1;
  /// Where each GtPoint is: an MMM site (score_LS, …; gt_head = the HMC's head centre).
  struct PointSource {
    int id = -1;       ///< site id
    int body = -1;     ///< body carrying it
  };
  std::array<PointSource, kGtPointCount> points;
  std::array<int, kGtPointCount> marker_geoms{};  ///< −1 when there are no markers
  /// qpos addresses of the robot joints set by the scenario (name → value already applied by
  /// setPose()).
  std::vector<std::pair<int, double>> fixed_qpos;
  std::shared_ptr<const sim::QposMap> mmm_map;  ///< the MMM layout ↔ this model's qpos
  int first_human_body = 0, last_human_body = 0;  ///< mjModel body id range of the human (inclusive)

  /// Sets qpos from one MMM frame (mm, rad) plus the fixed robot joints, and runs mj_forward
  /// (positions, cameras) — qvel stays zero.
  void setPose(mjData* d, const double* mmm_frame) const;
  /// World position (m) of a ground-truth point in the current state.
  Eigen::Vector3d pointWorld(const mjData* d, int point) const;
  bool isHumanBody(int body) const { return body >= first_human_body && body <= last_human_body; }
};

/// Builds the scene of a scenario. Throws InputError for robot joint names that do not exist.
StereoScene buildStereoScene(const StereoScenario& scenario, const StereoSceneOptions& options = {});

}  // namespace mmmsim::render

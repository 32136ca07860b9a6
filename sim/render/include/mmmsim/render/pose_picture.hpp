#pragma once
// Pictures of a model in given poses for reports (the checker's worst frame, adapt's before /
// after): each view is the model at one qpos with some geoms highlighted in red and the other
// collision geoms pale and see-through, seen by a free camera; the views are put side by side
// and PNG-encoded. Needs an OpenGL context (GLFW under X/Xvfb, or EGL surfaceless).
#include <Eigen/Core>
#include <optional>
#include <string>
#include <vector>

#include <mujoco/mujoco.h>

namespace mmmsim::render {

struct PoseView {
  Eigen::VectorXd qpos;         ///< the model's whole qpos (MuJoCo units)
  std::vector<int> hot_geoms;   ///< geoms drawn in red (the offending ones)
  double azimuth_deg = -90;     ///< MuJoCo free camera: −90 looks along −y, at the robot's front (+y side)
  double elevation_deg = -12;
  double distance_m = 2.4;
  /// Where the camera looks [m, world]; without it, at the centre of the hot geoms, and with none
  /// of those at the centre of mass of the root body's subtree.
  std::optional<Eigen::Vector3d> lookat_m;
};

/// The views side by side (each width × height pixels), PNG bytes. Throws std::runtime_error when
/// no OpenGL context can be made or rendering fails.
std::string renderPosesPng(const mjModel& model, const std::vector<PoseView>& views, int width = 640, int height = 480);

}  // namespace mmmsim::render

#pragma once
// The likelihood of one hmc configuration given one stereo frame, as an energy E (negative log
// likelihood up to a constant; the particle filter weighs with exp(−β·E)):
//   E = w_g · (1/M) Σ_m (1 − g_m)²  +  Σ_i d_i(s, c) / σ_d²  (+ an optional upright prior),
// with g_m the gradient map at the M contour samples of the model in both images and
// d_i = |f_i(s) − c_i|² for the measured head and hands (0 for a missing one), SPEC §8.
#include <array>
#include <cstdint>

#include "mmmsim/tracker/contour.hpp"
#include "mmmsim/tracker/gradient_map.hpp"
#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/measurement.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

struct CueOptions {
  bool gradient = true;
  bool distance = true;
  double gradient_weight = 40.0;    ///< w_g: energy of a mean (1 − g)² of 1
  double distance_sigma_m = 0.04;   ///< σ_d
  /// Prior on the torso tilt (rad): adds (tilt/σ)² with tilt the angle of the torso axis from the
  /// world vertical; 0 = off.
  double upright_sigma_rad = 0.35;
  ContourOptions contour;
};

/// Everything the cues read for one frame (gradient maps of both images and the measurement).
struct FrameObservation {
  const StereoRig* rig = nullptr;
  std::array<GradientMap, 2> gradient;
  Measurement measurement;
};

/// The parts of E, for diagnostics.
struct EnergyParts {
  double gradient = 0;     ///< mean (1 − g)² (before weighting)
  double distance = 0;     ///< Σ d_i / σ_d²
  double prior = 0;
  int contour_points = 0;
  double total = 0;
};

/// E of a configuration whose forward kinematics is `pose`. No allocation.
double evaluateEnergy(const HmcGeometry& geometry, const HmcPose& pose, const FrameObservation& frame, const CueOptions& options,
                      EnergyParts* parts = nullptr);

/// The model points the distance cue compares: head, left hand, right hand.
inline std::array<Eigen::Vector3d, kEntityCount> entityPoints(const HmcPose& pose) {
  return {pose.p_world_head_m, pose.p_world_hand_m[0], pose.p_world_hand_m[1]};
}

}  // namespace mmmsim::tracker

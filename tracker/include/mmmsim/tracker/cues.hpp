#pragma once
// The likelihood of one hmc configuration given one stereo frame, as an energy E (negative log
// likelihood up to a constant; the particle filter weighs with exp(−β·E)), split into three parts
// that depend on disjoint groups of DoF given the torso — torso (with head), left arm, right arm:
//   E_part = w_part · (1/M_part) Σ_m (1 − g_m)²  +  Σ_{i ∈ part} d_i(s, c) / σ_d²  (+ prior, torso),
// with g_m the gradient map at the M_part contour samples of the part in both images and
// d_i = |f_i(s) − c_i|² for the measured head (torso part) and hands (arm parts), 0 for a missing
// one (SPEC §8). The seed uses one mean over all M_g samples; per-part means let the particle
// filter weigh and resample the parts separately (partitioned sampling).
#include <array>
#include <cstdint>

#include "mmmsim/tracker/contour.hpp"
#include "mmmsim/tracker/gradient_map.hpp"
#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/measurement.hpp"
#include "mmmsim/tracker/partial_skin.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

struct CueOptions {
  bool gradient = true;
  bool distance = true;
  double gradient_weight = 40.0;    ///< w_g: energy of a mean (1 − g)² of 1 over the whole model
  /// Share of w_g of the torso part; each arm gets half of the rest.
  double torso_gradient_share = 0.4;
  double distance_sigma_m = 0.04;   ///< σ_d (across the viewing ray; along it the stereo depth error adds)
  /// Weight of the forearm-end terms (short sleeves, Measurement::tip_valid and elbow_valid): the
  /// same distance with the tip and elbow-end cue points (HmcGeometry), added to the arm's part.
  double tip_weight = 1.0;
  /// Prior on the torso tilt (rad): adds (tilt/σ)² with tilt the angle of the torso axis from the
  /// world vertical; 0 = off.
  double upright_sigma_rad = 0.35;
  /// Contour samples outside the image are not scored (false: they count as edge-less, cost 1,
  /// which pulls an arm that leaves the field of view back into it). A part with no sample in
  /// either image keeps the full cost.
  bool skip_outside_image = true;
  /// Weight of the out-of-view term (Measurement::out_of_view): a hand that has left the common
  /// view without a blob adds weight·(s/σ_d)², s = how far (m, at the hand's depth) its centre lies
  /// inside the nearer image border of the camera where it is least inside; 0 = off. The gradient
  /// cue alone pulls such an arm back onto the textured shirt in view.
  double out_of_view_weight = 1.0;
  /// σ (m) of the depth hold of an out-of-view hand (Measurement::held_depth_m); 0 = off. Tried
  /// 0.08–0.4 on hr3_step_point and lean_point: 0.25 and 0.3 passed both (the response is not
  /// monotonic: 0.08 held lean_point's still-rising arm 0.1 m too near, 22 %; 0.4 let step_point drift).
  double out_of_view_depth_sigma_m = 0.3;
  /// A merged hand blob (Measurement::merged): the distance cue counts only the part of the
  /// distance beyond this fraction of the blob's size from its centroid.
  double merge_inside_fraction = 0.3;
  /// Hand blobs that are only a piece of the skin a configuration shows (partial_skin.hpp).
  PartialSkinOptions partial_skin;
  ContourOptions contour;
};

/// Everything the cues read for one frame (gradient maps of both images and the measurement).
struct FrameObservation {
  const StereoRig* rig = nullptr;
  std::array<GradientMap, 2> gradient;
  Measurement measurement;
};

/// Index of the energy parts.
enum Part : int { kPartTorso = 0, kPartLeftArm = 1, kPartRightArm = 2 };
inline constexpr int kPartCount = 3;
inline constexpr int partOf(Segment s) {
  return (s == Segment::LeftUpperArm || s == Segment::LeftForearm) ? kPartLeftArm
         : (s == Segment::RightUpperArm || s == Segment::RightForearm) ? kPartRightArm
                                                                         : kPartTorso;
}

/// The parts of E, for diagnostics and the partitioned filter.
struct EnergyParts {
  std::array<double, kPartCount> part{};  ///< E_torso, E_left_arm, E_right_arm
  double gradient = 0;     ///< mean (1 − g)² over all samples (before weighting)
  double distance = 0;     ///< Σ d_i / σ_d²
  double prior = 0;
  int contour_points = 0;
  double total = 0;        ///< Σ parts
};

/// E of a configuration whose forward kinematics is `pose`. No allocation.
double evaluateEnergy(const HmcGeometry& geometry, const HmcPose& pose, const FrameObservation& frame, const CueOptions& options,
                      EnergyParts* parts = nullptr);

/// Depth (m, along the camera's optical axis) of the hand of arm `side` relative to its shoulder:
/// what the out-of-view depth hold keeps (Measurement::held_depth_m).
inline double handDepthFromShoulder(const PinholeCamera& camera, const HmcPose& pose, Side side) {
  return camera.R_cam_world.row(2).dot(pose.p_world_hand_m[side] - pose.p_world_shoulder_m[side]);
}

/// The model points the distance cue compares (skin-region centroids): head, left hand, right hand.
inline std::array<Eigen::Vector3d, kEntityCount> entityPoints(const HmcPose& pose) {
  return {pose.p_world_head_cue_m, pose.p_world_hand_cue_m[0], pose.p_world_hand_cue_m[1]};
}

}  // namespace mmmsim::tracker

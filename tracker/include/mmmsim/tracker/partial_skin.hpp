#pragma once
// A hand blob much shorter than the skin a configuration shows is only a piece of that skin: the
// shaded underside of a forearm curled up towards the camera (dark skin, light from above) falls
// out of the skin-colour band and only the lit hand remains. Its centroid then lies somewhere along
// the skin, not at the skin's centroid; scoring it against the centroid pulled the whole arm 0.2 m
// towards the camera (hr4_curl_overhead). Such a blob is compared with the nearest point where the
// centroid of a piece that long can lie.
// Whether a blob is a piece is decided per configuration: a small blob is either a forearm seen
// end-on (whole) or a piece of a forearm seen from the side, and the edge cue tells them apart.
#include <Eigen/Core>
#include <optional>

#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/measurement.hpp"

namespace mmmsim::tracker {

struct PartialSkinOptions {
  bool enabled = true;
  /// A blob is a piece for a configuration when its length is below this share of the length of
  /// the skin that configuration shows (projectedSkinLength).
  double length_fraction = 0.5;
  /// Lower bound of sin(forearm, viewing ray) when a blob length is turned into a length along the
  /// forearm (along the ray any length would fit).
  double min_sin = 0.25;
};

/// The measured hand blob a configuration is compared with.
struct SkinBlobObservation {
  Eigen::Vector3d p_world_m = Eigen::Vector3d::Zero();              ///< triangulated centroid
  Eigen::Vector3d ray_world = Eigen::Vector3d::UnitZ();             ///< unit viewing ray (left camera) through it
  Eigen::Vector3d p_world_camera_m = Eigen::Vector3d::Zero();       ///< left camera centre
  double length_m = 0;      ///< major-axis length across the ray (StereoBlob::length_m)
  double var_m2 = 0;        ///< distance-cue variance across the ray (σ_d²)
  double depth_var_m2 = 0;  ///< extra variance along the ray (stereo depth)
};

/// The blob of hand entity `entity` of a measurement, seen from `p_world_camera_m`, with the
/// distance cue's variance `var_m2` across the ray.
SkinBlobObservation skinBlobObservation(const Measurement& m, int entity, const Eigen::Vector3d& p_world_camera_m, double var_m2);

/// Length (m) of the skin interval [skin_lo_m, skin_hi_m] of arm `side` across the viewing ray from
/// `p_world_camera_m` through the hand: what a whole skin blob's major axis measures.
double projectedSkinLength(const HmcGeometry& geometry, const HmcPose& pose, Side side, const Eigen::Vector3d& p_world_camera_m);

/// When `pose` shows `blob` as a piece of the skin of arm `side`: z (m, along the forearm axis
/// from the elbow, < 0 towards the hand) of the point elbow + z·axis that the distance cue compares
/// with the blob, i.e. the point of the skin interval, shrunk at both ends by half the blob's length
/// along the axis, nearest to the measurement in the cue's metric. Nothing for a whole blob (its
/// model point is the skin centroid, HmcPose::p_world_hand_cue_m).
std::optional<double> partialSkinPoint(const HmcGeometry& geometry, const HmcPose& pose, Side side, const SkinBlobObservation& blob,
                                       const PartialSkinOptions& options);

}  // namespace mmmsim::tracker

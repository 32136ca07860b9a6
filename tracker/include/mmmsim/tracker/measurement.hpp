#pragma once
// The distance cue's measurement: 3D positions of the head and the two hands, labelled from the
// triangulated skin blobs — on the first frame by their arrangement (head highest, hands by side),
// afterwards by the nearest predicted position (one-to-one, gated). A missing entity stays invalid
// and contributes nothing (d_i = 0 in the seed's notation).
#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <vector>

#include "mmmsim/tracker/side.hpp"
#include "mmmsim/tracker/skin_blobs.hpp"

namespace mmmsim::tracker {

enum Entity : int { kHead = 0, kLeftHand = 1, kRightHand = 2 };
inline constexpr int kEntityCount = 3;

/// The hand entity of a side, and the side of a hand entity (kLeftHand or kRightHand).
inline constexpr Entity handEntity(Side side) { return side == Side::Left ? kLeftHand : kRightHand; }
inline constexpr Side sideOfHand(int hand_entity) { return hand_entity == kLeftHand ? Side::Left : Side::Right; }

struct Measurement {
  std::array<bool, kEntityCount> valid{};
  std::array<Eigen::Vector3d, kEntityCount> p_world_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  std::array<double, kEntityCount> size_m{};  ///< equivalent diameter of the blob (StereoBlob::size_m)
  std::array<double, kEntityCount> length_m{};  ///< major-axis length of the blob (StereoBlob::length_m)
  std::array<int, kEntityCount> blob{-1, -1, -1};  ///< index of the stereo blob used, −1 = none
  /// Unit viewing ray (world) from the left camera to the point and the extra standard deviation
  /// along it (m) that the stereo depth adds (setDepthUncertainty; zero = isotropic).
  std::array<Eigen::Vector3d, kEntityCount> ray_world{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  std::array<double, kEntityCount> depth_sigma_m{};
  /// Short sleeves: the forearm ends of each side ([0] left), the triangulated centroids of the
  /// distal (tip) and proximal (elbow end) caps of the hand-and-forearm blob (hand_tip.hpp), with
  /// their viewing rays and depth σ as above.
  PerSide<bool> tip_valid{}, elbow_valid{};
  PerSide<Eigen::Vector3d> p_world_tip_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  PerSide<Eigen::Vector3d> p_world_elbow_end_m{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  PerSide<Eigen::Vector3d> tip_ray_world{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  PerSide<Eigen::Vector3d> elbow_ray_world{Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitZ()};
  PerSide<double> tip_depth_sigma_m{}, elbow_depth_sigma_m{};
  /// The entity's blob is cut off by the image border: its centroid is biased towards the part in
  /// view, and the distance cue and the IK proposals do not use it (set for short-sleeve hands whose
  /// elbow end is measured instead).
  std::array<bool, kEntityCount> cut{};
  /// Hands whose blob is cut: the planes of the image borders (and common-view crops) that cut it,
  /// (n, c) with n·p + c ≥ 0 on the visible side (world, m). The distance cue then compares the
  /// centroid with the middle of the model's skin that lies on the visible side (cut_planes.hpp).
  PerSide<std::array<Eigen::Vector4d, 8>> cut_plane{};
  PerSide<int> cut_planes{};
  /// A side border (or common-view crop) is among them.
  PerSide<bool> cut_by_column{};
  /// Hands ([0] left) without a blob whose predicted position lies outside the image of at least
  /// one camera: the hand has left the common view. The distance cue then scores how far the
  /// model's hand lies inside both images (CueOptions::out_of_view_weight), because a hand in view
  /// would have given a blob.
  PerSide<bool> out_of_view{};
  /// For those hands: the depth (m, along the left camera's optical axis) of the hand relative to
  /// its shoulder in the estimate of the last frame in which the hand was measured. A hand out of
  /// view leaves only the arm in view, whose depth the stereo pair hardly sees (an arm held
  /// sideways has edges along the epipolar lines); the distance cue holds this depth.
  PerSide<double> held_depth_m{};
  /// Hands ([0] left) whose blob is a merge with the other hand's or the head's (hands crossing,
  /// a hand at the face): the blob's centroid lies between the two, so the distance cue only keeps
  /// the hand within merge_inside_fraction of the blob's size around it, and no IK proposal,
  /// forearm end or partial-skin point is taken from it. The hand keeps its velocity through the
  /// merge, which is what keeps the identities when two hands pass each other.
  PerSide<bool> merged{};
  int count() const { return valid[0] + valid[1] + valid[2]; }
};

struct LabelOptions {
  double gate_m = 0.30;            ///< a blob farther than this from the prediction is not that entity
  double max_head_size_m = 0.40;   ///< larger blobs are merges (hand in front of the face …): not used
  double max_hand_size_m = 0.25;
  /// First frame: a hand blob is farther than this from the head blob only when it is not a hand.
  double max_hand_from_head_m = 1.0;
  /// A hand without a blob shares the other hand's (or the head's) blob when its prediction lies
  /// within half that blob's size plus this margin (m) of its centroid; ≤ 0 = never.
  double merge_margin_m = 0.08;
};

/// The distance cue's metric: |δ|² with its component along the unit viewing ray `ray` weighted by
/// 1/(var + depth_var) instead of 1/var (δ = model − measured, m; variances m²).
inline double rayWeightedSquaredDistance(const Eigen::Vector3d& delta, const Eigen::Vector3d& ray, double var, double depth_var) {
  const double along = delta.dot(ray);
  const double across_sq = std::max(0.0, delta.squaredNorm() - along * along);
  return across_sq / var + along * along / (var + depth_var);
}

/// Sets ray_world and depth_sigma_m of the valid entities: a disparity error of `disparity_sigma_px`
/// moves a point at depth Z by Z²/(f·b)·σ along the ray.
void setDepthUncertainty(Measurement& m, const StereoRig& rig, double disparity_sigma_px);

/// Joins a neck that the segmentation separated from its head (a shadow under the chin): a smaller
/// blob 0.05–0.25 m straight below (within 0.08 m sideways) a head-sized one (≥ `min_head_size_m`)
/// is merged into it (area-weighted centroids in both images, triangulated again), so that the head
/// measurement is always head and neck as the model's head cue point assumes.
void mergeNecks(std::vector<StereoBlob>& blobs, const StereoRig& rig, double min_head_size_m = 0.15);

/// First frame: the highest blob (world z) is the head, the next two largest are the hands; the
/// person is assumed to face the left camera, so a hand on the person's right (+x of a frame facing
/// the camera) is the right hand.
Measurement labelWithoutPrior(const std::vector<StereoBlob>& blobs, const StereoRig& rig, const LabelOptions& options);

/// Later frames: the labelling (each blob to at most one entity, entities may stay empty) that
/// minimises the summed squared distances to `predicted_world_m`, within the gate.
Measurement labelWithPrior(const std::vector<StereoBlob>& blobs, const std::array<Eigen::Vector3d, kEntityCount>& predicted_world_m,
                           const LabelOptions& options);

/// Where the arms can reach, for re-acquiring a hand that the gate lost.
struct ArmReach {
  PerSide<Eigen::Vector3d> p_world_shoulder_m;  ///< predicted shoulders, [0] left
  Eigen::Vector3d right_world = Eigen::Vector3d::UnitX();  ///< the torso's right axis
  double reach_m = 0;  ///< shoulder → hand cue point, arm straight
};

/// labelWithPrior, then re-acquisition (below), then merges: a hand still without a blob whose
/// prediction lies on the other hand's or the head's blob (LabelOptions::merge_margin_m) shares it
/// (Measurement::merged, set for the hand that shares and the hand whose blob it is).
/// Re-acquisition: a hand left without a blob takes a remaining hand-sized
/// blob (not the head's) within reach of its shoulder (reach_m + gate/2), the one nearest to its
/// prediction; when both hands are missing and two such blobs remain, they are assigned by their
/// side along right_world. Without it a hand that once lagged by more than the gate behind its
/// blob (a fast arm) stays lost for good, because the IK proposals need the measurement.
Measurement labelWithPrior(const std::vector<StereoBlob>& blobs, const std::array<Eigen::Vector3d, kEntityCount>& predicted_world_m,
                           const LabelOptions& options, const ArmReach& reach);

}  // namespace mmmsim::tracker

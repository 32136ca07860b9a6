#pragma once
// The tracker's view of the 14-DoF hmc model: its state vector, its kinematics, the primitive
// shapes whose contours the gradient cue projects (the subject's appearance model), the points the
// distance cue compares, and a fixed-size forward kinematics for the particle filter's hot loop.
// Units: metres and radians (the hmc text files use millimetres: toHmcFileVector/fromHmcFileVector).
// Frames: world x = subject's right, y = forward, z = up (SPEC §1). The base frame ("torso") sits
// at the MMM root (hip-joint height on the midline), so f1 maps the hmc base onto the MMM root.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "mmmsim/tracker/side.hpp"

namespace mmmsim::tracker {

inline constexpr int kHmcDof = 14;
/// tx ty tz (m), BTx BTz BTy, LSx LSz LSy, LEx, RSx RSz RSy, REx (rad): the hmc layout order.
using HmcState = Eigen::Matrix<double, kHmcDof, 1>;

/// Indices into HmcState.
enum HmcIndex : int {
  kTx = 0, kTy, kTz, kBTx, kBTz, kBTy,
  kLSx, kLSz, kLSy, kLEx,
  kRSx, kRSz, kRSy, kREx,
};

/// Index of the first shoulder angle and the elbow angle of a side.
inline constexpr int shoulderIndex(Side side) { return side == Side::Left ? kLSx : kRSx; }
inline constexpr int elbowIndex(Side side) { return side == Side::Left ? kLEx : kREx; }

enum class Segment : int { Torso = 0, Head, LeftUpperArm, LeftForearm, RightUpperArm, RightForearm };
inline constexpr int kSegmentCount = 6;
inline constexpr Segment upperArm(Side side) { return side == Side::Left ? Segment::LeftUpperArm : Segment::RightUpperArm; }
inline constexpr Segment forearm(Side side) { return side == Side::Left ? Segment::LeftForearm : Segment::RightForearm; }

enum class Shape {
  Sphere,     ///< centre p0, radius r0
  Cone,       ///< truncated cone from p0 (radius r0) to p1 (radius r1); a cylinder when r0 == r1
  Capsule,    ///< cylinder p0–p1 of radius r0 with hemispherical ends
  Ellipsoid,  ///< centre p0, semi-axes radii (along the segment axes)
};

/// Which skin region a primitive belongs to (what the skin-colour segmentation finds).
enum class Skin {
  None,       ///< clothing
  Head,       ///< head and neck
  Hand,       ///< hand (and wrist)
  Forearm,    ///< skin only when the sleeves are short
};

/// One primitive shape rigidly attached to a segment; positions in the segment frame (m).
struct Primitive {
  Segment segment = Segment::Torso;
  Shape shape = Shape::Sphere;
  Eigen::Vector3d p0_seg_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1_seg_m = Eigen::Vector3d::Zero();
  double r0_m = 0, r1_m = 0;
  Eigen::Vector3d radii_m = Eigen::Vector3d::Zero();  ///< ellipsoid semi-axes
  Skin skin = Skin::None;
  bool contour = true;  ///< false: only counts for the skin regions (hidden inside others' outline)
  bool cap0 = true;     ///< capsules: the end cap at p0 is part of the outline

  /// Area of its silhouette seen from the side (m²): the weight of its centre in a skin blob.
  double sideArea() const;
  Eigen::Vector3d centre() const { return 0.5 * (p0_seg_m + p1_seg_m); }
};

/// Sizes and limits of the hmc model of one subject.
struct HmcGeometry {
  double height_m = 1.75;
  /// Shoulder joint centres in the torso frame, [0] left (−x), [1] right (+x).
  PerSide<Eigen::Vector3d> p_torso_shoulder_m;
  double upper_arm_m = 0;         ///< shoulder → elbow, along −z of the upper arm in the zero pose
  double forearm_m = 0;           ///< elbow → wrist
  double wrist_to_hand_m = 0;     ///< wrist → hand centre (the reported hand point, MMM score_Hand)
  Eigen::Vector3d p_torso_head_m = Eigen::Vector3d::Zero();  ///< head centre (the reported head point)
  std::vector<Primitive> primitives;
  HmcState lower, upper;          ///< joint limits (translations in m)

  /// Distance-cue points: where the centroid of each skin region lies (area-weighted centres of
  /// its primitives), head in the torso frame, hand in the forearm frame (same for both sides up to
  /// the mirror, which does not change a point on the axis). Set by updateSkinCentroids().
  Eigen::Vector3d p_torso_head_cue_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_forearm_hand_cue_m = Eigen::Vector3d::Zero();
  /// Short sleeves only: the centroid of the distal kTipCapFraction of the skin region's length
  /// along the forearm axis (about the hand centre), the point the hand-tip measurement
  /// (hand_tip.hpp) is compared with. Forearm frame, on the axis.
  Eigen::Vector3d p_forearm_hand_tip_cue_m = Eigen::Vector3d::Zero();
  static constexpr double kTipCapFraction = 0.4;
  /// Short sleeves only: the middle of the proximal cap (one forearm diameter long) of the skin
  /// region, one forearm radius below the elbow on the forearm axis (hand_tip.hpp). Forearm frame.
  Eigen::Vector3d p_forearm_elbow_cue_m = Eigen::Vector3d::Zero();
  /// The visible skin of the hand region along the forearm axis, z from skin_lo_m (the hand's end)
  /// to skin_hi_m (the sleeve's edge: the elbow with short sleeves, the wrist with long ones).
  double skin_lo_m = 0, skin_hi_m = 0;
  bool short_sleeves = false;

  /// Recomputes the distance-cue points for the given clothing.
  void updateSkinCentroids(bool short_sleeves_);
  /// Distance from the elbow to the hand cue point along the forearm (m).
  double handCueFromElbow() const { return -p_forearm_hand_cue_m.z(); }

  /// The hmc proportions of SPEC §2 (KIT fractions of H) with the human appearance below.
  static HmcGeometry fromHeight(double height_m);
};

/// Replaces the primitives by the appearance of the mmmsim human as rendered (MMM capsules plus
/// the renderer's flesh volumes, fractions of H): torso and pelvis ellipsoids, head capsule and
/// neck, tapered upper arms and forearms, hands; then updates the skin centroids (long sleeves).
void setHumanAppearance(HmcGeometry& geometry);

/// Forward kinematics of one state, world frame, metres.
struct HmcPose {
  std::array<Eigen::Matrix3d, kSegmentCount> R_world_segment;
  std::array<Eigen::Vector3d, kSegmentCount> p_world_segment_m;  ///< segment frame origins
  PerSide<Eigen::Vector3d> p_world_shoulder_m, p_world_elbow_m, p_world_wrist_m, p_world_hand_m;
  Eigen::Vector3d p_world_head_m;
  /// The distance-cue points (skin-region centroids).
  Eigen::Vector3d p_world_head_cue_m;
  PerSide<Eigen::Vector3d> p_world_hand_cue_m;
  PerSide<Eigen::Vector3d> p_world_hand_tip_cue_m;  ///< HmcGeometry::p_forearm_hand_tip_cue_m
  PerSide<Eigen::Vector3d> p_world_elbow_cue_m;     ///< HmcGeometry::p_forearm_elbow_cue_m

  const Eigen::Matrix3d& R(Segment s) const { return R_world_segment[static_cast<int>(s)]; }
  const Eigen::Vector3d& p(Segment s) const { return p_world_segment_m[static_cast<int>(s)]; }
};

/// Fills `pose` for `q`; no allocation. Rotations are core's composeEuler(kXZY) (R_X'Z'Y'(α, β, γ) =
/// Rx(α)·Rz(β)·Ry(γ), the MMM convention). The base rotation is R_world_ref·R_X'Z'Y'(q[3..5]); the hmc
/// model itself has R_world_ref = I (the tracker uses a reference yaw to stay away from gimbal lock).
void forwardKinematics(const HmcGeometry& geometry, const HmcState& q, HmcPose& pose,
                       const Eigen::Matrix3d& R_world_ref = Eigen::Matrix3d::Identity());

/// Clamps every entry of q into [lower, upper].
void clampToLimits(const HmcGeometry& geometry, HmcState& q);

/// hmc text-file vector (mm, rad) ↔ state (m, rad).
HmcState fromHmcFileVector(const Eigen::Matrix<double, kHmcDof, 1>& file_vector);
Eigen::Matrix<double, kHmcDof, 1> toHmcFileVector(const HmcState& q);

}  // namespace mmmsim::tracker

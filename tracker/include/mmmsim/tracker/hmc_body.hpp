#pragma once
// The tracker's view of the 14-DoF hmc model: its state vector, the sizes of its primitive shapes
// and a fixed-size forward kinematics used in the particle filter's hot loop. Units: metres and
// radians (the hmc text files use millimetres; convert with toHmcFileVector/fromHmcFileVector).
// Frames: world x = subject's right, y = forward, z = up (SPEC §1). The base frame ("torso") sits
// at the MMM root (hip-joint height on the midline), so f1 maps the hmc base onto the MMM root.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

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

/// Index of the first shoulder angle and the elbow angle of side s (0 = left, 1 = right).
inline constexpr int shoulderIndex(int side) { return side == 0 ? kLSx : kRSx; }
inline constexpr int elbowIndex(int side) { return side == 0 ? kLEx : kREx; }

enum class Segment : int { Torso = 0, Head, LeftUpperArm, LeftForearm, RightUpperArm, RightForearm };
inline constexpr int kSegmentCount = 6;
inline constexpr Segment upperArm(int side) { return side == 0 ? Segment::LeftUpperArm : Segment::RightUpperArm; }
inline constexpr Segment forearm(int side) { return side == 0 ? Segment::LeftForearm : Segment::RightForearm; }

enum class Shape {
  Sphere,   ///< centre p0, radius r0
  Cone,     ///< truncated cone from p0 (radius r0) to p1 (radius r1); a cylinder when r0 == r1
  Capsule,  ///< cylinder p0–p1 of radius r0 with hemispherical ends
};

/// One primitive shape rigidly attached to a segment; positions in the segment frame (m).
struct Primitive {
  Segment segment = Segment::Torso;
  Shape shape = Shape::Sphere;
  Eigen::Vector3d p0_seg_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d p1_seg_m = Eigen::Vector3d::Zero();
  double r0_m = 0, r1_m = 0;
  bool skin = false;  ///< head and hands: what the skin-colour segmentation is expected to find
};

/// Sizes and limits of the hmc model of one subject.
struct HmcGeometry {
  double height_m = 1.75;
  /// Shoulder joint centres in the torso frame, [0] left (−x), [1] right (+x).
  std::array<Eigen::Vector3d, 2> p_torso_shoulder_m;
  double upper_arm_m = 0;         ///< shoulder → elbow, along −z of the upper arm in the zero pose
  double forearm_m = 0;           ///< elbow → wrist
  double wrist_to_hand_m = 0;     ///< wrist → hand centre (the distance-cue point of a hand)
  Eigen::Vector3d p_torso_head_m = Eigen::Vector3d::Zero();  ///< head centre (the distance-cue point)
  std::vector<Primitive> primitives;
  HmcState lower, upper;          ///< joint limits (translations in m)

  /// The hmc proportions of SPEC §2 (KIT fractions of H) with primitive sizes from typical widths.
  static HmcGeometry fromHeight(double height_m);
};

/// Forward kinematics of one state, world frame, metres.
struct HmcPose {
  std::array<Eigen::Matrix3d, kSegmentCount> R_world_segment;
  std::array<Eigen::Vector3d, kSegmentCount> p_world_segment_m;  ///< segment frame origins
  std::array<Eigen::Vector3d, 2> p_world_shoulder_m, p_world_elbow_m, p_world_wrist_m, p_world_hand_m;
  Eigen::Vector3d p_world_head_m;

  const Eigen::Matrix3d& R(Segment s) const { return R_world_segment[static_cast<int>(s)]; }
  const Eigen::Vector3d& p(Segment s) const { return p_world_segment_m[static_cast<int>(s)]; }
};

/// R_X'Z'Y'(α, β, γ) = Rx(α)·Rz(β)·Ry(γ), inline for the hot loop (same as core's composeEuler(kXZY)).
Eigen::Matrix3d rotationXZY(double alpha, double beta, double gamma);

/// Fills `pose` for `q`; no allocation. The base rotation is R_world_ref·R_X'Z'Y'(q[3..5]); the hmc
/// model itself has R_world_ref = I (the tracker uses a reference yaw to stay away from gimbal lock).
void forwardKinematics(const HmcGeometry& geometry, const HmcState& q, HmcPose& pose,
                       const Eigen::Matrix3d& R_world_ref = Eigen::Matrix3d::Identity());

/// Clamps every entry of q into [lower, upper].
void clampToLimits(const HmcGeometry& geometry, HmcState& q);

/// hmc text-file vector (mm, rad) ↔ state (m, rad).
HmcState fromHmcFileVector(const Eigen::Matrix<double, kHmcDof, 1>& file_vector);
Eigen::Matrix<double, kHmcDof, 1> toHmcFileVector(const HmcState& q);

}  // namespace mmmsim::tracker

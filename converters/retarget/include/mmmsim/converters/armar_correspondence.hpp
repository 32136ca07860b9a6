#pragma once
// The fixed frame correspondence between MMM segments and the ARMAR-III links that play their
// role, worked out once from the ARMAR-III description (converters/retarget/README.md has the
// table and the reasoning). f2 (MMM → ARMAR-III), its inverse and `mmmsim score` all use it.
//
// For a segment S with ARMAR link L, `R_link_segment` is the constant rotation with
//   R_world_S(MMM) = R_world_L(ARMAR) · R_link_segment
// whenever f2 reproduces the segment exactly. The MMM's joint frames are world-aligned in its zero
// pose; ARMAR's link frames follow the Simox DH conventions and its zero pose has the upper arms
// 15° out and the forearms pointing forward, so R_link_segment is NOT simply the link's zero-pose
// orientation for the arms: it is built from the joint axes (x = the flexion axis that follows
// the segment, z = the segment's long axis pointing towards its parent joint), which is what
// makes the elbow and wrist maps exact affine maps between angles.
#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/converters/three_axis_solver.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::converters {

/// One segment pair. Body names are those of the MMM and ARMAR-III descriptions (and MJCF).
struct SegmentCorrespondence {
  std::string segment;     ///< "torso", "head", "upperarm_l", "forearm_l", "hand_l", ... (score keys)
  std::string mmm_body;    ///< e.g. "BT", "BUN", "LS", "LE", "LW"
  std::string armar_body;  ///< e.g. "Hip_Yaw", "Head_Tilt", "Upperarm_L", "Underarm_L", "Hand_L"
  Eigen::Matrix3d R_link_segment = Eigen::Matrix3d::Identity();
  std::string rule;        ///< how R_link_segment was fixed (one line, for reports and the README)
  /// True where f2 reproduces the segment's orientation exactly for every MMM input (limits
  /// aside): torso, head, upper arms, forearms, hands. False where the structures differ (the
  /// level platform vs the MMM root; ARMAR's neck link vs the MMM's vc7–skullbase segment).
  bool exact = true;
};

/// mmm_angle = sign · armar_angle + offset_rad (one MMM Euler angle ↔ one ARMAR joint).
struct AngleMap {
  int armar_index = -1;  ///< index in armar3Layout()
  int mmm_index = -1;    ///< index in mmmLayout()
  double sign = 1, offset_rad = 0;
  double toMmm(double armar) const { return sign * armar + offset_rad; }
  double toArmar(double mmm) const { return sign * (mmm - offset_rad); }
};

/// A three-axis ARMAR group and where its joints live in armar3Layout().
struct ArmarGroup {
  std::string name;  ///< "hip", "neck", "shoulder_l", "shoulder_r"
  ThreeAxisChain chain;
  std::array<int, 3> armar_index;
  std::array<AngleRange, 3> ranges;
};

class ArmarCorrespondence {
 public:
  /// Works the correspondence out from an ARMAR-III description (buildArmar3(), possibly with a
  /// robot profile's limits). Throws std::invalid_argument when the structure does not allow the
  /// exact maps (a body or joint missing, elbow/wrist axes not perpendicular, ...).
  explicit ArmarCorrespondence(const models::ModelDescription& armar3);

  const std::vector<SegmentCorrespondence>& segments() const { return segments_; }
  const SegmentCorrespondence& segment(const std::string& name) const;

  // Groups solved with the three-axis solver (see f2_armar.hpp for the targets).
  // hip:        R_platform_torso·C_torso              = R_P ∘ R_VT6 (with the root's tilt)
  // shoulder_s: C_torsoᵀ·R_torso_upperarm·C_upperarm  = R_SC ∘ R_S
  // neck:       C_torsoᵀ·R_torso_neck3 (Neck 1–3)     = R_VC7 ∘ R_SB ∘ (R_neck3_head(t)·C_head)ᵀ
  const ArmarGroup& hip() const { return hip_; }
  const ArmarGroup& neck() const { return neck_; }
  const ArmarGroup& shoulder(int side) const { return shoulder_[side]; }  ///< 0 left, 1 right

  /// Head_Tilt ↔ SB α (the redundancy rule: the upper pitch copies the skullbase flexion).
  const AngleMap& headTilt() const { return head_tilt_; }
  /// R_neck3_head(t)·C_head as a function of the tilt: fixed part and tilt axis (Neck_3 frame).
  const Eigen::Matrix3d& neck3ToTiltBody() const { return Q_neck3_tilt_; }
  const Eigen::Vector3d& tiltAxis() const { return tilt_axis_; }
  const Eigen::Matrix3d& headCorrespondence() const { return C_head_; }

  /// Elbow: LE α ↔ Elbow, LE β ↔ Underarm. Wrist: LW α ↔ Wrist 1, LW γ ↔ Wrist 2.
  const std::array<AngleMap, 2>& elbow(int side) const { return elbow_[side]; }
  const std::array<AngleMap, 2>& wrist(int side) const { return wrist_[side]; }

  /// Platform: X/Y slides (mm) and yaw; the hip centre in the platform frame (mm).
  int platformX() const { return platform_x_; }
  int platformY() const { return platform_y_; }
  int platformYaw() const { return platform_yaw_; }
  AngleRange platformYawRange() const { return ranges_[platform_yaw_]; }
  const Eigen::Vector2d& hipOffsetXY_mm() const { return hip_offset_xy_mm_; }

  /// ARMAR joints f2 does not drive (the eyes: Cameras, Eye_Left, Eye_Right); f2 sets them to 0.
  const std::vector<int>& undrivenJoints() const { return undriven_; }

  /// Ranges of all ARMAR joints in armar3Layout() order (slides: unlimited here).
  const std::vector<AngleRange>& ranges() const { return ranges_; }
  int dof() const { return static_cast<int>(ranges_.size()); }

 private:
  std::vector<SegmentCorrespondence> segments_;
  ArmarGroup hip_, neck_;
  std::array<ArmarGroup, 2> shoulder_;
  AngleMap head_tilt_;
  Eigen::Matrix3d Q_neck3_tilt_, C_head_;
  Eigen::Vector3d tilt_axis_;
  std::array<std::array<AngleMap, 2>, 2> elbow_, wrist_;
  int platform_x_ = -1, platform_y_ = -1, platform_yaw_ = -1;
  Eigen::Vector2d hip_offset_xy_mm_ = Eigen::Vector2d::Zero();
  std::vector<AngleRange> ranges_;
  std::vector<int> undriven_;
};

/// ARMAR-III's correspondence as the converters use it (`mmmsim convert`, Python's f2): from the
/// kinematics-only description (no allowed-collision list), with the joint ranges of the robot
/// profile at `profile_path` when one is given (InputError for a bad profile file).
std::shared_ptr<const ArmarCorrespondence> kinematicArmarCorrespondence(const std::string& profile_path = {});

}  // namespace mmmsim::converters

#pragma once
// f3: task space 6D (a hand pose per frame, e.g. from a Polhemus Fastrak) → the 7 arm DoF of the
// MMM (θS (3), θE (2), θW (2)), by closed-form inverse kinematics with the elbow placed by the
// Soechting–Flanders model (soechting_flanders.hpp), as in the seed's conversion example 3.
//
// Input per frame: `x y z α β γ t` — the WRIST centre (the MMM's LW joint) in world coordinates
// [mm], the orientation of the MMM hand frame in the world as Euler angles [rad] in a given
// intrinsic convention (default Z-Y'-X'' = azimuth, elevation, roll), t [ms]. A sensor mounted
// elsewhere on the hand must be transformed to this pose first.
//
// Per frame: (1) the shoulder–wrist distance fixes the elbow flexion; a target beyond reach
// (farther than upper arm + forearm, or closer than the MMM's 160° elbow flexion allows) is
// marked and moved along the shoulder–wrist line to the nearest reachable distance; (2) the
// elbow lies on a circle about that line: the point of the circle nearest the elbow predicted by
// Soechting–Flanders (upper-arm elevation and yaw) is taken; (3) the shoulder (X'Z'Y', relative
// to the sternoclavicular frame) follows from the upper arm's direction and the elbow axis;
// (4) forearm roll (elbow β) and the wrist (α, γ) reproduce the hand orientation exactly — they
// form a Z'X'Y' chain — choosing between its two solutions by the MMM limits, then continuity.
// Reported per frame: the wrist position and hand orientation residuals (0 up to rounding for
// reachable targets), reachability, and whether the result leaves the MMM's human limits.
#include <array>
#include <vector>

#include "mmmsim/converters/soechting_flanders.hpp"
#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/core/motion.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::converters {

/// The arm's attachment in the world for one frame (from the MMM torso pose).
struct ArmBase {
  Eigen::Vector3d p_world_shoulder_mm;   ///< centre of the shoulder joint (LS / RS)
  Eigen::Matrix3d R_world_clavicle;      ///< frame the shoulder rotates in (after SC)
  Eigen::Matrix3d R_world_torso;         ///< torso frame (after VT6): Soechting–Flanders' axes
};

struct ArmLengths {
  double upper_arm_mm = 0, forearm_mm = 0;
};

/// The 7 arm values in MMM order: S (α, β, γ), E (α, β), W (α, γ).
using ArmAngles = std::array<double, 7>;

struct F3FrameReport {
  bool reachable = true;             ///< false: target moved to the nearest reachable distance
  double position_error_mm = 0;      ///< |wrist(FK) − target|
  double orientation_error_rad = 0;  ///< geodesic angle between hand(FK) and target
  bool outside_human_limits = false; ///< some angle outside the MMM limits (not clamped)
  Eigen::Vector3d p_world_elbow_mm = Eigen::Vector3d::Zero();
  Eigen::Vector3d p_world_elbow_predicted_mm = Eigen::Vector3d::Zero();  ///< Soechting–Flanders
  ArmPosturePrediction prediction;
  bool marked() const { return !reachable || outside_human_limits; }
};

class ArmIk {
 public:
  /// side 0 = left, 1 = right; `ranges` are the MMM limits of the 7 arm values (order as ArmAngles).
  ArmIk(int side, ArmLengths lengths, std::array<AngleRange, 7> ranges,
        const SoechtingFlandersTable& table = kSoechtingFlanders1989);

  /// Solves one frame. `previous` (may be null) is the previous frame's result (continuity).
  ArmAngles solve(const ArmBase& base, const Eigen::Vector3d& p_world_wrist_mm, const Eigen::Matrix3d& R_world_hand,
                  const ArmAngles* previous, F3FrameReport& report) const;

  /// Forward kinematics of the same arm: wrist position and hand rotation in the world.
  void forward(const ArmBase& base, const ArmAngles& q, Eigen::Vector3d& p_world_wrist_mm, Eigen::Matrix3d& R_world_hand,
               Eigen::Vector3d* p_world_elbow_mm = nullptr) const;

  int side() const { return side_; }
  const ArmLengths& lengths() const { return lengths_; }
  /// Reach: the shoulder–wrist distances the arm can take [mm].
  double minReach_mm() const { return min_reach_mm_; }
  double maxReach_mm() const { return lengths_.upper_arm_mm + lengths_.forearm_mm; }

 private:
  int side_;
  ArmLengths lengths_;
  std::array<AngleRange, 7> ranges_;
  SoechtingFlandersTable table_;
  double min_reach_mm_ = 0;
};

/// The task-space 6D layout: x, y, z [mm], α, β, γ [rad] (read with the seed's text framing:
/// 6 numbers, then the timestamp).
const LayoutPtr& task6dLayout();

struct F3Options {
  int side = 1;                              ///< 0 left, 1 right
  EulerSequence euler{{Axis::Z, Axis::Y, Axis::X}};  ///< azimuth, elevation, roll
  SoechtingFlandersTable table = kSoechtingFlanders1989;
};

/// f3 for a motion: every frame of `task` (task6dLayout()) → an MMM motion (52) whose other joints
/// come from `torso` (an MMM motion with one frame, used for all, or as many frames as `task`;
/// nullptr = the standing zero pose at the origin). `mmm` is the MMM description (buildMmm) that
/// gives the arm lengths, the shoulder position and the limits. Throws InputError when `torso`
/// has a different number of frames.
Motion taskToMmm(const Motion& task, const Motion* torso, const models::ModelDescription& mmm, const F3Options& options,
                 std::vector<F3FrameReport>* reports = nullptr);

}  // namespace mmmsim::converters

#pragma once
// Generic retargeting MMM → a robot given by its definition (models/robots/<name>.json; G1 first).
// Per frame a bounded nonlinear least-squares problem in the robot's layout joints (floating base
// + hinges, MuJoCo units inside), solved with the project's one LM (converters/solve), warm-started
// from the previous frame:
//   √(w_o·w_b) · log(R_rw_b(q) · R_target_bᵀ)                  per segment b (rad; w_b: the definition's weight)
//   √w_l · (p_rw_L(q) − p_rw_root(q) − t_L) / ℓ_L               per landmark L (fraction of ℓ_L)
//   √w_p · (p_rw_pelvis(q) − t_pelvis) / ℓ_leg                  the base position (the axes the joints move)
//   √w_c · (p_rw_foot(q) − p_pinned)                            per stance foot (m)
//   √w_f · min(0, z_lowest(q) − z_floor)                         per sole sphere (capsule ends; m)
//   √w_prev · (q − q_previous)                                  continuity and regularisation
//   √w_s · max(0, d_target − d_pair(q))                          per checked self-contact pair (m)
// bounds: the MJCF joint ranges shrunk by the checker's margin (the base is unbounded).
// Alignment (README.md): the MMM zero pose maps exactly to the robot's reference pose (the
// definition's retarget_reference, else q = 0), standing on the floor: R_target_b = A · R_mw_s · C_b
// with A = R_robot_mmm and C_b = Aᵀ · R_rw_b(reference) (every MMM body is world-aligned at zero).
#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::converters {

/// Stance detection on the MMM motion (the foot's ankle centre, MMM world, mm and ms).
struct StanceOptions {
  double height_mm = 40.0;       ///< ankle at most this above its standing height …
  double speed_mm_s = 250.0;     ///< … and slower than this (3D, central difference)
  int min_frames = 3;            ///< shorter runs are not stance (a foot brushing past)
};

struct RobotRetargetOptions {
  double orientation_weight = 1.0;   ///< w_o per rad²
  double landmark_weight = 0.5;      ///< w_l per (fraction of the limb length)²
  double pelvis_weight = 4.0;        ///< w_p per (fraction of the leg length)²
  double contact_weight = 1e4;       ///< w_c per m²: 1 cm of stance-foot slip costs as much as 1 rad of segment error
  double floor_weight = 1e6;         ///< w_f per m² below the floor: 1 mm in costs as much as 1 rad of segment error
  double limit_margin = 0.005;       ///< bounds = joint ranges shrunk by this (rad, m): the checker's JOINT_LIMIT margin
  double previous_weight = 1e-4;     ///< w_prev per rad² or m²: tie-break, keeps H positive definite
  int max_iterations = 30;           ///< LM linear solves per frame (10× on the first frame)
  bool foot_contact = true;          ///< pin stance feet (needs the definition's feet and floor)
  /// Self-collision as a constraint: every pair the checker's SELF_COLLISION checks (the model's
  /// contact pairs between moving bodies) kept self_clearance_m + self_buffer_m apart, by a
  /// one-sided penalty solved in shifted-penalty rounds (sim/self_distance.hpp, as adapt's
  /// constrained retargeting of ARMAR-III).
  bool self_collision = true;
  double self_clearance_m = 0.0;     ///< the checker's clearance (SELF_COLLISION, --clearance)
  double self_buffer_m = 0.002;      ///< planned beyond it (the check also looks between frames)
  double collision_weight = 1e6;     ///< per m² inside the target distance: 1 mm costs as much as 1 rad of segment error
  StanceOptions stance;
  /// The robot layout row (file units: mm, rad) the MMM zero pose maps to; empty: the
  /// definition's retarget_reference, or every joint 0 (the robot's zero pose) when it has none.
  /// The base columns are ignored (the base stands on the floor).
  Eigen::VectorXd reference_row;
};

/// The options for a robot: the defaults with the definition's `retarget_options` applied
/// (models/README.md; ARMAR-III's definition sets its own weights).
RobotRetargetOptions retargetOptions(const models::RobotDefinition& definition);

/// One segment correspondence after alignment (for reports and tests).
struct AlignedSegment {
  std::string name;        ///< the definition's key, e.g. "upper_arm_left"
  std::string mmm_body;    ///< MMM body, e.g. "LS"
  int robot_body = -1;     ///< MuJoCo body id
  /// The robot body's reference-pose orientation in MMM world axes: the target is
  /// R_rw_b = R_robot_mmm · R_mw_s · C, so the MMM zero pose (R_mw_s = I) gives the robot body's
  /// own reference-pose orientation.
  Eigen::Matrix3d C = Eigen::Matrix3d::Identity();
  double weight = 1.0;     ///< the definition's segment weight (× orientation_weight)
};

struct RobotRetargetReport {
  int frames = 0;
  long long iterations = 0;                ///< LM linear solves over all frames
  int frames_not_converged = 0;
  std::vector<std::string> feet;           ///< names of the feet with stance detection
  std::vector<int> stance_frames;          ///< per foot: frames pinned
  std::vector<std::vector<char>> stance;   ///< per foot, per frame
  double seconds = 0;                      ///< wall time of the solve loop
};

class RobotRetarget {
 public:
  /// `robot`: the definition's MJCF compiled with its floating base as six joints; `layout`: its
  /// trajectory layout (validate::layoutOfModel); `mmm_height_m`: the MMM body height. Throws
  /// InputError naming the definition for a body, site or joint the model lacks.
  RobotRetarget(const sim::Model& robot, LayoutPtr layout, const models::RobotDefinition& definition, double mmm_height_m,
                RobotRetargetOptions options = {});
  ~RobotRetarget();
  RobotRetarget(const RobotRetarget&) = delete;
  RobotRetarget& operator=(const RobotRetarget&) = delete;

  /// The robot trajectory of an MMM motion (mmmLayout, mm/rad/ms): robot layout, one row per frame,
  /// the same timestamps. Deterministic.
  Motion retarget(const Motion& mmm, RobotRetargetReport* report = nullptr) const;

  /// The robot layout row the MMM zero pose maps to: the reference pose, base at the standing height.
  Eigen::VectorXd zeroPoseRow() const;
  const std::vector<AlignedSegment>& segments() const;
  /// Per segment (segments() order), per frame: the angle between the robot body of `robot`'s
  /// frame and the aligned MMM segment of `mmm`'s frame [deg] (same frame count).
  std::vector<std::vector<double>> segmentErrorsDeg(const Motion& mmm, const Motion& robot) const;
  /// Limb ratio robot/human per landmark (report): "hand_left" → 0.6, …
  std::vector<std::pair<std::string, double>> limbRatios() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mmmsim::converters

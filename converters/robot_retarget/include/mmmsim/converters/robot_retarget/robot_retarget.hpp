#pragma once
// Generic retargeting MMM → a robot given by its definition (models/robots/<name>.json; G1 first).
// Per frame a bounded nonlinear least-squares problem in the robot's layout joints (floating base
// + hinges, MuJoCo units inside), solved with the project's one LM (converters/solve), warm-started
// from the previous frame:
//   √(w_o·w_b) · log(R_rw_b(q) · R_target_bᵀ)                  per segment b (rad; w_b: the definition's weight)
//   √w_l · (p_rw_L(q) − p_rw_root(q) − t_L) / ℓ_L               per landmark L (fraction of ℓ_L)
//   √w_p · (p_rw_pelvis(q) − t_pelvis) / ℓ_leg                  the base position (the axes the joints move)
//   √w_c · (p_rw_foot(q) − p_pinned)                            per stance foot (m; its target flat)
//   √w_s · (p_rw_foot(q) − p_swing(t))                          per planned swing foot (m)
//   √w_f · min(0, z_lowest(q) − z_floor − lift)                  per sole sphere (capsule ends; m)
//   √w_com · (c_xy(q) − c_planned)                              the CoM, balance passes only (m)
//   √w_prev · (q − q_previous)                                  continuity and regularisation
//   √w_s · max(0, d_target − d_pair(q))                          per checked self-contact pair (m)
// bounds: the MJCF joint ranges shrunk by the checker's margin (the base is unbounded).
// Alignment (README.md): the MMM zero pose maps exactly to the robot's reference pose (the
// definition's retarget_reference, else q = 0), standing on the floor: R_target_b = A · R_mw_s · C_b
// with A = R_robot_mmm and C_b = Aᵀ · R_rw_b(reference) (every MMM body is world-aligned at zero).
// Passes (robots with feet and a floating base): a first pass pins each stance foot where it
// touches down; the foot plan (swing paths with a clearance, flights turned into support) is
// solved in a second; the balance correction (off by default) then shifts the pelvis target and
// pulls the robot's centre of mass onto a path whose projection stays inside the support polygon
// (README.md).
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

/// The feet between their stance pins (a swing foot never grazes the floor while it moves).
struct SwingOptions {
  bool enabled = true;             ///< plan the swing feet (else they follow their landmarks, as in the first pass)
  double clearance_mm = 40.0;      ///< lowest sole point between the ramps: twice FOOT_SKATING's 20 mm stance height
  double weight = 1e3;             ///< per m² towards the swing path between the ramps (w_c at the pins): a leg that cannot reach
                                   ///< it compromises; the clearance (w_f) holds anyway (1e2 left a knee JUMP on kitml_00001)
  double ramp_ms = 100.0;          ///< rise after lift-off and descent before touch-down (at most a third of the swing)
  bool flight_to_support = true;   ///< a flight phase (no foot in stance) becomes support on the take-off pins; the
                                   ///< rest of the motion is shifted back by the flight's displacement
};

/// The balance correction of the pelvis' horizontal path (robots with feet and a floating base).
struct BalanceOptions {
  /// Off by default: on kitml_00001 it brings the CoM inside (158 → 55 frames closer than 20 mm,
  /// the worst −143 → −11 mm) but the pulled base twists the hips at the hand-overs (JUMP 9, one
  /// FOOT_SKATING); README.md.
  bool enabled = false;
  double com_margin_mm = 20.0;     ///< the CoM's projection at least this inside the support polygon (every stance frame)
  double zmp_margin_mm = 10.0;     ///< the cart-table ZMP's margin (soft: 10⁻⁴ of the static weight)
  double plan_slack_mm = 3.0;      ///< planned this much further inside than the margins (the IK follows within mm)
  double min_double_support_ms = 200.0;  ///< a hand-over from foot to foot keeps both down this long (the CoM
                                   ///< moves across then): the lift-off later, the touch-down earlier
  double com_weight = 1e4;         ///< per m² between the robot's CoM and its planned path (as w_c: 1 cm costs 1)
  int max_iterations = 2;          ///< re-solves following the planned CoM path
  double tolerance_mm = 2.0;       ///< stop when the CoM is this close to its planned path on every frame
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
  SwingOptions swing;
  BalanceOptions balance;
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

/// What the balance correction did; margins are signed distances inside the support polygon (mm,
/// negative outside), over the frames with at least one stance foot. "before": the motion with the
/// foot plan but without the correction; "after": the output.
struct BalanceReport {
  bool applied = false;
  int iterations = 0;                      ///< re-solves
  int support_frames = 0;                  ///< frames with a stance foot
  double largest_pelvis_shift_mm = 0;      ///< horizontal
  int com_outside_before = 0, com_outside_after = 0;  ///< support frames with the CoM closer than com_margin_mm
  int zmp_outside_before = 0, zmp_outside_after = 0;  ///< … the cart-table ZMP closer than zmp_margin_mm
  double com_margin_min_before_mm = 0, com_margin_min_after_mm = 0;
  double zmp_margin_min_before_mm = 0, zmp_margin_min_after_mm = 0;
  std::vector<double> com_margin_mm;       ///< per frame, the output's (NaN without support)
  std::vector<double> zmp_margin_mm;       ///< per frame, the output's at its own timing (NaN without support)
};

struct RobotRetargetReport {
  int frames = 0;
  long long iterations = 0;                ///< LM linear solves over all passes and frames
  int frames_not_converged = 0;            ///< of the last pass (the output's)
  std::vector<std::string> feet;           ///< names of the feet with stance detection
  std::vector<int> stance_frames;          ///< per foot: frames pinned in the output
  std::vector<std::vector<char>> stance;   ///< per foot, per frame: pinned in the output (after the foot plan)
  int passes = 0;                          ///< solves over the whole motion
  int flights = 0, flight_frames = 0;      ///< flight phases of the MMM motion turned into support
  double largest_flight_shift_mm = 0;      ///< the largest displacement a flight removed
  int merged_swings = 0;                   ///< short swings back to the same place kept on the floor
  int lengthened_double_supports = 0;      ///< hand-overs given min_double_support_ms
  BalanceReport balance;
  double seconds = 0;                      ///< wall time of the solve loop
};

/// What RobotRetarget::settleContacts changed.
struct SettleReport {
  int stance_phases = 0;                   ///< over all feet
  int frames_not_converged = 0;
  double largest_foot_move_mm = 0;         ///< a foot site, any frame
  double largest_hinge_change_rad = 0;     ///< any joint but the floating base's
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

  /// `path` (robot layout: a retargeting's output `planned` after a low-pass, same frames) moved,
  /// frame by frame and as little as possible, back onto its contacts: every segment keeps the
  /// path's orientation (a stance foot turned flat), each foot's stance phase (`stance`: per foot,
  /// per frame, as RobotRetargetReport::stance) stands on one point of the floor (where `planned`
  /// put it), no sole is below the floor, the self-distance is planned as in retarget(). The frames
  /// within the swing ramp of a phase share its offset, fading out. Deterministic.
  Motion settleContacts(const Motion& path, const Motion& planned, const std::vector<std::vector<char>>& stance,
                        SettleReport* report = nullptr) const;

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

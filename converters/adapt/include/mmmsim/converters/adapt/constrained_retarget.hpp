#pragma once
// adapt, stage 2: constrained retargeting. Per frame, a bounded nonlinear least-squares problem
// in the robot's joints, solved with the project's one bounded LM (converters/solve):
//   residuals  √w_s · log(R_world_s(q) · R_world_s(q_ref)ᵀ)       per segment s (world frame, rad)
//              √w_h · (p_world_h(q) − p_world_h(q_ref)) / L_arm    per hand h (fraction of the arm length)
//              √w_prior · (q − q_ref)                             towards the closed-form solution
//              √w_prev  · (q − q_previous)                        towards the previous output frame
//              √w_c · max(0, c + b − d_pair(q))                   per contact closer than c + b
//   bounds     the joint ranges minus the checker's margin
// q_ref is f2's (unconstrained, maybe infeasible) solution: its segment orientations are the MMM's
// wherever f2 is exact, so matching them matches the human (the metric `mmmsim score` uses).
// d_pair is MuJoCo's signed distance of a checked geom pair (mj_collision on a private copy with
// margins, the checker's tuning), linearised with the contact normal and mj_jac at both witness
// points, as mink's collision-avoidance limit does; c is the checker's clearance, b a planning
// buffer. The penalty's target is shifted out by the remaining deficit and the frame solved again
// (the shifted-penalty form of the augmented Lagrangian method) until d ≥ c + b − 10 µm; the
// re-check confirms. A frame that is feasible with the buffer (in bounds, every pair ≥ c + b apart) is
// left exactly as it is.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mmmsim/sim/model.hpp"

namespace mmmsim::adapt {

struct SegmentTarget {
  std::string name;     ///< e.g. "upperarm_l" (report key)
  int body = -1;        ///< robot body id
  double weight = 1.0;  ///< per rad²
};

struct HandTarget {
  std::string name;         ///< "hand_l"
  int body = -1;            ///< body whose origin is the hand (wrist) centre
  double arm_length_m = 1;  ///< the position error is divided by it
  double weight = 1.0;      ///< per (fraction of the arm length)²
};

struct RetargetSetup {
  const sim::Model* model = nullptr;  ///< the robot; contacts as the checker sees them (its excludes)
  std::vector<int> qpos_adr;          ///< per variable (trajectory column): its qpos address
  Eigen::VectorXd lower, upper;       ///< per variable, MuJoCo units, margins already applied
  std::vector<SegmentTarget> segments;
  std::vector<HandTarget> hands;
};

struct RetargetOptions {
  double clearance_m = 0.0;         ///< the checker's SELF_COLLISION clearance
  double buffer_m = 0.002;          ///< planned beyond the clearance (room for sampling between frames)
  double collision_weight = 1e6;    ///< w_c per m²: 1 mm inside costs as much as 1 rad of segment error
  double prior_weight = 1e-2;       ///< w_prior per rad² (keeps joints no residual sees, e.g. the eyes, and the base)
  /// w_prev per rad²: a tie-break only. Larger values make the solution lag behind its targets and
  /// jump back where a frame turns feasible again (hysteresis).
  double previous_weight = 1e-4;
  int max_iterations = 40;          ///< LM linear solves per frame
};

struct FrameOutcome {
  bool solved = false;         ///< false: f2's output was feasible and kept as is
  int iterations = 0;
  bool converged = false;
  double min_distance_m = 0;   ///< smallest self-distance of the output (+∞ when no pair is within the margin)
  bool feasible = false;       ///< output in bounds and every pair ≥ clearance + buffer − 10 µm
};

class ConstrainedRetarget {
 public:
  /// Throws std::invalid_argument when the setup is inconsistent (sizes, ids, lower > upper).
  ConstrainedRetarget(const RetargetSetup& setup, const RetargetOptions& options);
  ~ConstrainedRetarget();
  ConstrainedRetarget(const ConstrainedRetarget&) = delete;
  ConstrainedRetarget& operator=(const ConstrainedRetarget&) = delete;

  int variables() const;
  const RetargetOptions& options() const;

  /// One frame. q_ref: the closed-form solution (targets); q_previous: the previous output frame
  /// or nullptr; buffer_m: this frame's planning buffer (≥ options().buffer_m when the re-check
  /// asked for more); q_out: the result. Allocation-free after the first call.
  FrameOutcome solveFrame(const Eigen::VectorXd& q_ref, const Eigen::VectorXd* q_previous, double buffer_m, Eigen::VectorXd& q_out);

  /// Smallest self-distance at q (+∞ when no checked pair is within the copy's margin) [m].
  double minDistance(const Eigen::VectorXd& q);
  /// In bounds and every checked pair at least clearance + buffer_m apart.
  bool feasible(const Eigen::VectorXd& q, double buffer_m);
  /// Inside the planning bounds.
  bool inBounds(const Eigen::VectorXd& q) const;

 private:
  class Problem;
  std::unique_ptr<Problem> problem_;
};

}  // namespace mmmsim::adapt

#include "mmmsim/core/motion.hpp"

namespace mmmsim::adapt {

struct RetargetPathReport {
  int frames = 0;
  int frames_solved = 0;                 ///< frames that were not feasible as given (or forced)
  int frames_infeasible = 0;             ///< solved, but still not feasible with the buffer
  std::vector<char> solved;              ///< per frame
  std::vector<int> infeasible_frames;
  /// Frames feasible as given but solved all the same: the straight path to them from the
  /// previous (solved) output frame was not clear.
  std::vector<int> continuity_frames;
  long long iterations = 0;              ///< LM linear solves over all frames
  double min_distance_in_m = 0, min_distance_out_m = 0;  ///< smallest self-distance over all frames
};

/// Stage 2 over a path: frames × variables, MuJoCo units (rad, m). Frame k is solved when it is
/// forced (force[k], e.g. by a re-check) or not feasible with buffer_m[k], or when the straight
/// path to it from the previous solved frame is not clear (continuity_frames); otherwise copied
/// bit for bit. Each solved frame starts from q_ref(k) plus the previous frame's correction and
/// is pulled towards the previous output frame (continuity).
FrameMatrix retargetPath(ConstrainedRetarget& retarget, const FrameMatrix& q_ref, const std::vector<double>& buffer_m,
                         const std::vector<char>& force, RetargetPathReport* report = nullptr);

}  // namespace mmmsim::adapt

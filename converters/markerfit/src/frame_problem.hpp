#pragma once
// The data one frame's least-squares problem reads (shared by the LM and the Ceres solver):
// residuals √w_k·(p_world_site_k − p_world_marker_k) [m] for the visible markers plus the prior
// λ·(q − q_prior) per DoF (λ in m/rad; m/m for the root translation); bounds from the joint limits.
#include <Eigen/Core>
#include <vector>

#include <mujoco/mujoco.h>

namespace mmmsim::markerfit::detail {

struct FrameProblem {
  mjModel* model = nullptr;  ///< the solver's private copy (owned by FrameSolver; calibration moves its sites)
  mjData* data = nullptr;    ///< scratch state (owned with it); holds some iterate's kinematics after a solve
  std::vector<int> site_ids;    ///< one per fitted marker
  std::vector<double> sqrt_w;   ///< √weight per fitted marker
  double prior = 0.0;           ///< λ [m/rad]
  Eigen::VectorXd lower, upper; ///< qpos bounds (±inf where a joint is unlimited)
};

/// What the caller hands a solver for one frame.
struct FrameTargets {
  const Eigen::Matrix3Xd* targets_m = nullptr;  ///< marker k at col(k) [m, world]
  const std::vector<char>* visible = nullptr;   ///< marker k used iff visible[k]
  const Eigen::VectorXd* q_prior = nullptr;     ///< qpos the prior pulls towards
};

struct SolveResult {
  int iterations = 0;      ///< Jacobian evaluations (LM) / Ceres iterations
  bool converged = false;  ///< a convergence test stopped it (not the iteration limit)
};

}  // namespace mmmsim::markerfit::detail

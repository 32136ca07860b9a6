#pragma once
// One frame's problem (frame_problem.hpp) solved by a hand-written bounded Levenberg–Marquardt
// on the 52×52 normal equations (fixed-size Eigen, Cholesky), no heap allocation per solve.
//   H = Σ_k w_k J_kᵀJ_k + λ²I,  g = Σ_k w_k J_kᵀ(p_k − t_k) + λ²(q − q_prior)
// with J_k from mj_jacSite (after mj_kinematics + mj_comPos) restricted to the DoF on the chain
// from the root to marker k's body (the other columns are zero). Step: (H + μ·diag H)·δ = −g on
// the free DoF; a DoF sitting on a bound whose gradient points outwards is held (active set);
// the step is projected into the bounds. μ follows Nielsen's gain-ratio rule, starting small
// each frame (warm start). Stops when an accepted step is tiny, lowers the cost by a tiny
// fraction, or the projected gradient vanishes.
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <array>
#include <vector>

#include "frame_problem.hpp"

namespace mmmsim::markerfit::detail {

struct LmSettings {
  double step_tolerance = 1e-5;      ///< stop when an accepted step's largest |Δq| is below this [rad or m]
  double cost_tolerance = 1e-4;      ///< … or it lowers the cost by less than this fraction of the cost
  double gradient_tolerance = 1e-12; ///< … or the largest free gradient entry is below this [m²/rad]
  double initial_damping = 1e-3;     ///< μ at the start of every frame (relative to diag H)
};

class LmSolver {
 public:
  static constexpr int kDof = 52;  ///< the MMM's qpos size (the solver requires nq == nv == kDof)
  static constexpr int kMaxBoundRounds = 4;

  /// Throws std::invalid_argument when the model's nq is not kDof.
  explicit LmSolver(const FrameProblem& problem, LmSettings settings = {});

  /// q: in the start (clamped into the bounds), out the solution. Counts iterations as linear
  /// solves (accepted or rejected steps); stops after max_iterations.
  SolveResult solve(const FrameTargets& frame, Eigen::VectorXd& q, int max_iterations);

 private:
  using Mat = Eigen::Matrix<double, kDof, kDof>;
  using Vec = Eigen::Matrix<double, kDof, 1>;

  /// Forward kinematics at q; returns the cost ½‖r‖² [m²].
  double evaluate(const Vec& q, const FrameTargets& frame);
  /// step_ from the damped normal equations at q_ with the held DoF fixed; free DoF whose step
  /// would cross a bound are fixed at the bound and the rest re-solved (up to kMaxBoundRounds).
  /// False when the damped matrix is not positive definite.
  bool computeStep(double mu, const std::array<char, kDof>& held);
  /// H_, g_ at q; requires the kinematics of q in the data (evaluate(q) just before).
  void linearise(const Vec& q, const FrameTargets& frame);

  const FrameProblem& p_;
  LmSettings settings_;
  Vec lower_, upper_;
  /// Per marker: the DoF on its kinematic chain (dof indices) and their count.
  std::vector<std::array<int, kDof>> chain_;
  std::vector<int> chain_length_;
  std::array<double, 3 * kDof> jac_{};  // mj_jacSite output, 3 × nv row-major
  /// Free × free part of the damped system: dynamic size up to kDof, stored in place (no heap).
  using FreeMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, kDof, kDof>;
  using FreeVec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, kDof, 1>;
  Mat H_;
  Vec g_, step_, q_, q_try_, q_prior_;
  FreeMat A_free_;
  FreeVec rhs_free_;
  Eigen::LLT<FreeMat, Eigen::Lower> llt_;
};

}  // namespace mmmsim::markerfit::detail

#pragma once
// One frame's marker problem (frame_problem.hpp) for the project's bounded Levenberg–Marquardt
// (converters/solve/bounded_lm.hpp), on the 52×52 normal equations (fixed-size Eigen):
//   H = Σ_k w_k J_kᵀJ_k + λ²I,  g = Σ_k w_k J_kᵀ(p_k − t_k) + λ²(q − q_prior)
// with J_k from mj_jacSite (after mj_kinematics + mj_comPos) restricted to the DoF on the chain
// from the root to marker k's body (the other columns are zero).
#include <Eigen/Core>
#include <array>
#include <vector>

#include "frame_problem.hpp"
#include "mmmsim/converters/solve/bounded_lm.hpp"

namespace mmmsim::markerfit::detail {

using LmSettings = solve::LmSettings;

class LmSolver {
 public:
  static constexpr int kDof = 52;  ///< the MMM's qpos size (the solver requires nq == nv == kDof)

  /// Throws std::invalid_argument when the model's nq is not kDof.
  explicit LmSolver(const FrameProblem& problem, LmSettings settings = {});

  /// q: in the start (clamped into the bounds), out the solution. Counts iterations as linear
  /// solves (accepted or rejected steps); stops after max_iterations.
  SolveResult solve(const FrameTargets& frame, Eigen::VectorXd& q, int max_iterations);

 private:
  using Vec = solve::BoundedLm<kDof>::Vec;
  using Mat = solve::BoundedLm<kDof>::Mat;

  /// The marker residuals and the prior of one frame, as the solver sees them.
  class MarkerProblem final : public solve::LeastSquaresProblem<kDof> {
   public:
    explicit MarkerProblem(const FrameProblem& p);
    void setFrame(const FrameTargets& frame, const Vec& q_prior) { frame_ = &frame, q_prior_ = q_prior; }
    /// Forward kinematics at q; returns the cost ½‖r‖² [m²].
    double cost(const Vec& q) override;
    /// H, g at q; requires the kinematics of q in the data (cost(q) just before).
    void normalEquations(const Vec& q, Mat& H, Vec& g) override;

   private:
    const FrameProblem& p_;
    const FrameTargets* frame_ = nullptr;
    Vec q_prior_;
    /// Per marker: the DoF on its kinematic chain (dof indices) and their count.
    std::vector<std::array<int, kDof>> chain_;
    std::vector<int> chain_length_;
    std::array<double, 3 * kDof> jac_{};  // mj_jacSite output, 3 × nv row-major
  };

  MarkerProblem problem_;
  solve::BoundedLm<kDof> lm_;
  Vec q_;
};

}  // namespace mmmsim::markerfit::detail

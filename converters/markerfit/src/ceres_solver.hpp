#pragma once
// One frame's problem (frame_problem.hpp) solved by Ceres: Levenberg–Marquardt, dense QR, the
// joint limits as parameter bounds, the analytic Jacobian from mj_jacSite after mj_kinematics +
// mj_comPos. The ceres::Problem is built once and re-solved per frame (Ceres itself allocates
// inside each Solve).
#include <memory>

#include "frame_problem.hpp"

namespace mmmsim::markerfit::detail {

class CeresSolver {
 public:
  explicit CeresSolver(const FrameProblem& problem);
  ~CeresSolver();
  CeresSolver(const CeresSolver&) = delete;
  CeresSolver& operator=(const CeresSolver&) = delete;

  /// q: in the start (clamped into the bounds), out the solution.
  SolveResult solve(const FrameTargets& frame, Eigen::VectorXd& q, int max_iterations);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mmmsim::markerfit::detail

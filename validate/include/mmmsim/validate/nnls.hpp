#pragma once
// Non-negative least squares, small and dense: the contact-force distribution of the dynamics
// checks (one problem per frame, a few dozen unknowns, six equations). Eigen 3.4.0 has no NNLS
// (unsupported/Eigen/NNLS came after it), so this is Lawson and Hanson's active-set method
// (Solving Least Squares Problems, 1974, ch. 23) on the normal equations, with an optional
// Tikhonov term and a warm start.
#include <Eigen/Core>

namespace mmmsim::validate {

struct NnlsResult {
  Eigen::VectorXd x;   ///< the minimiser, every entry ≥ 0
  int iterations = 0;  ///< outer iterations (variables freed) + inner steps (variables bound again)
  bool converged = false;  ///< false only when the iteration cap was hit (x is then feasible but not optimal)
};

/// argmin over x ≥ 0 of ‖A x − b‖² + ridge·‖x‖². With ridge > 0 the minimiser is unique and, among
/// the x that fit equally well, spreads x evenly (the least-norm one as ridge → 0). Starts from
/// the unconstrained minimiser's positive entries, so a problem whose unconstrained solution is
/// already non-negative is solved in one factorisation.
NnlsResult nonNegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double ridge = 0.0);

}  // namespace mmmsim::validate

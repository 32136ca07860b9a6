#pragma once
// The keep-mode QP of one joint on a window of frames, solved by a primal-dual interior-point
// method (Mehrotra predictor–corrector) whose Newton systems are pentadiagonal:
//   min ½ Σ (y_k − q_k)²  over the frames k of the window [first, last), y = q outside,
//   s.t. lo ≤ y_k ≤ hi, |y_k+1 − y_k| ≤ b_v,k, |α y_k − (α+γ) y_k+1 + γ y_k+2| ≤ b_a,k
// for every row that touches the window (α = dt/dt0, γ = dt/dt1 with dt the median step: the
// checker's non-uniform second difference times dt). Each row is divided by its bound and the
// variables measured in JointRows::scale, so every bound is ±1 and the steps are O(1).
#include <vector>

#include "pentadiagonal.hpp"

namespace mmmsim::adapt::detail {

/// One joint's trajectory and bounds (all frames).
struct JointRows {
  const double* q = nullptr;        ///< n positions [rad or m]
  int n = 0;
  double lo = 0, hi = 0;            ///< position bounds (may be ±infinity)
  std::vector<double> step_bound;   ///< n − 1: |y_k+1 − y_k| ≤ step_bound[k]
  std::vector<double> alpha, gamma; ///< n − 2: second-difference weights of row k (frames k, k+1, k+2)
  std::vector<double> accel_bound;  ///< n − 2: |α y_k − (α+γ) y_k+1 + γ y_k+2| ≤ accel_bound[k]
  double scale = 1;                 ///< the variables' unit [rad or m]: y = q + scale·e
};

struct WindowResult {
  bool converged = false;
  bool infeasible = false;  ///< stopped early: no trajectory in the window meets the rows with the outside held
  int iterations = 0;
  bool left_active = false, right_active = false;  ///< a row reaching outside the window is at a bound
};

class WindowProjection {
 public:
  /// Solves on [first, last); writes y for those frames into y_out[first..last).
  /// Stops when the primal and dual residuals and the mean complementarity are ≤ tolerance
  /// (scaled units: bounds are ±1, variables in JointRows::scale), or after max_iterations.
  WindowResult solve(const JointRows& rows, int first, int last, double* y_out, int max_iterations, double tolerance);

 private:
  struct Row {
    int frame;           ///< first frame of the row's support
    double c[3];         ///< coefficients on frames frame, frame+1, frame+2 (e units)
    double offset;       ///< row value at e = 0
    double lo, hi;       ///< scaled bounds (may be ±infinity)
    bool crossing;       ///< the support reaches outside the window
  };
  void buildRows(const JointRows& rows, int first, int last);
  void newtonSolve(const std::vector<double>& rc_lo, const std::vector<double>& rc_hi);

  std::vector<Row> rows_;
  int first_ = 0, m_ = 0;
  std::vector<double> inv_s_lo_, inv_s_hi_, inv_z_lo_, inv_z_hi_, mask_lo_, mask_hi_;
  std::vector<double> e_, best_e_, s_lo_, s_hi_, z_lo_, z_hi_, r_lo_, r_hi_, w_lo_, w_hi_;
  std::vector<double> de_, ds_lo_, ds_hi_, dz_lo_, dz_hi_, rc_lo_, rc_hi_, rhs_, d0_, d1_, d2_, f0_, f1_, f2_;
  PentadiagonalLdlt ldlt_;
};

}  // namespace mmmsim::adapt::detail

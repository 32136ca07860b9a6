#pragma once
// The project's one bounded nonlinear least-squares solver (marker fitting and adapt's
// retargeting use it): Levenberg–Marquardt on the Gauss–Newton normal equations a problem
// supplies, with box bounds by an active set.
//
//   minimise ½‖r(x)‖²  subject to  lower ≤ x ≤ upper
//
// The problem gives the cost ½‖r(x)‖² and, at the point of its last cost() call, H = JᵀJ (plus
// whatever the problem adds, e.g. a prior's λ²I) and g = Jᵀr. A step solves (H + μ·diag H)·δ = −g
// on the free variables; a variable on a bound whose gradient points outwards is held; a free
// variable whose step would cross a bound is fixed at the bound and the rest re-solved (up to
// kMaxBoundRounds); the step is projected into the box. μ follows Nielsen's gain-ratio rule and
// starts small every solve (warm start). Stops when an accepted step is tiny, lowers the cost by a
// tiny fraction, or the free gradient vanishes.
//
// N is the number of variables at compile time (fixed-size Eigen, no heap allocation per solve),
// or Eigen::Dynamic with the size given to the constructor (storage allocated once there).
#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmmsim::solve {

struct LmSettings {
  double step_tolerance = 1e-5;       ///< stop when an accepted step's largest |Δx| is below this
  double cost_tolerance = 1e-4;       ///< … or it lowers the cost by less than this fraction of the cost
  double gradient_tolerance = 1e-12;  ///< … or the largest free gradient entry is below this
  double initial_damping = 1e-3;      ///< μ at the start of every solve (relative to diag H)
};

struct LmResult {
  int iterations = 0;      ///< linear solves (accepted or rejected steps)
  bool converged = false;  ///< a convergence test stopped it (not the iteration limit)
  double cost = 0;         ///< ½‖r‖² at the returned point
};

/// What a problem gives the solver. normalEquations(x) is only called right after cost(x) at the
/// same x, so a problem may keep the kinematics of the last cost() call and reuse them.
template <int N>
class LeastSquaresProblem {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  virtual ~LeastSquaresProblem() = default;
  /// ½‖r(x)‖²; may be +∞ or NaN where the problem is undefined (the step is rejected).
  virtual double cost(const Vec& x) = 0;
  /// H (symmetric, the full matrix) and g at x, the point of the last cost() call.
  virtual void normalEquations(const Vec& x, Mat& H, Vec& g) = 0;
};

template <int N>
class BoundedLm {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  using Mat = Eigen::Matrix<double, N, N>;
  static constexpr int kMaxBoundRounds = 4;

  /// `lower`/`upper` (±∞ where unbounded) fix the size n. Throws std::invalid_argument when they
  /// differ in size, are empty or lower > upper somewhere.
  BoundedLm(const Vec& lower, const Vec& upper, LmSettings settings = {}) : lower_(lower), upper_(upper), settings_(settings) {
    const int n = static_cast<int>(lower.size());
    if (n == 0 || upper.size() != n) throw std::invalid_argument("BoundedLm: bounds of different or zero size");
    for (int i = 0; i < n; ++i)
      if (!(lower[i] <= upper[i])) throw std::invalid_argument("BoundedLm: lower bound above upper bound");
    H_.resize(n, n), g_.resize(n), step_.resize(n), x_.resize(n), x_try_.resize(n), displacement_.resize(n);
    A_free_.resize(n, n), rhs_free_.resize(n), held_.resize(n), fixed_.resize(n), free_index_.resize(n);
  }

  int size() const { return static_cast<int>(lower_.size()); }
  const Vec& lower() const { return lower_; }
  const Vec& upper() const { return upper_; }
  void setBounds(const Vec& lower, const Vec& upper) { lower_ = lower, upper_ = upper; }
  const LmSettings& settings() const { return settings_; }
  void setSettings(const LmSettings& settings) { settings_ = settings; }

  /// x: in the start (clamped into the bounds), out the solution. At most max_iterations linear
  /// solves.
  LmResult solve(LeastSquaresProblem<N>& problem, Vec& x_inout, int max_iterations) {
    const int n = size();
    x_ = x_inout.cwiseMax(lower_).cwiseMin(upper_);
    LmResult result;
    double cost = problem.cost(x_);
    problem.normalEquations(x_, H_, g_);
    double mu = settings_.initial_damping, nu = 2.0;
    bool fresh = true;  // H_, g_ belong to x_ and the active set must be recomputed
    while (result.iterations < max_iterations) {
      if (fresh) {
        double g_free = 0.0;
        for (int i = 0; i < n; ++i) {
          held_[i] = (x_[i] <= lower_[i] && g_[i] > 0.0) || (x_[i] >= upper_[i] && g_[i] < 0.0);
          if (!held_[i]) g_free = std::max(g_free, std::abs(g_[i]));
        }
        if (g_free < settings_.gradient_tolerance) {
          result.converged = true;
          break;
        }
        fresh = false;
      }
      ++result.iterations;
      if (!computeStep(mu)) {
        mu *= nu, nu *= 2.0;
        continue;
      }
      x_try_ = (x_ + step_).cwiseMax(lower_).cwiseMin(upper_);
      step_ = x_try_ - x_;
      const double predicted = -(g_.dot(step_) + 0.5 * step_.dot(H_ * step_));
      const double cost_try = problem.cost(x_try_);
      const double gain = predicted > 0.0 ? (cost - cost_try) / predicted : -1.0;
      if (gain > 0.0 && std::isfinite(cost_try)) {
        const double decrease = cost - cost_try;
        x_ = x_try_;
        cost = cost_try;
        mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
        nu = 2.0;
        if (step_.cwiseAbs().maxCoeff() < settings_.step_tolerance || decrease < settings_.cost_tolerance * (cost + decrease)) {
          result.converged = true;
          break;
        }
        problem.normalEquations(x_, H_, g_);  // the problem's last cost() was at x_try_ == x_
        fresh = true;
      } else {
        if (step_.cwiseAbs().maxCoeff() < settings_.step_tolerance) {
          result.converged = true;  // no step that lowers the cost is left
          break;
        }
        mu *= nu, nu *= 2.0;
        if (mu > 1e12) break;
      }
    }
    x_inout = x_;
    result.cost = cost;
    return result;
  }

 private:
  using FreeMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, N, N>;
  using FreeVec = Eigen::Matrix<double, Eigen::Dynamic, 1, Eigen::ColMajor, N, 1>;
  using Flags = Eigen::Matrix<signed char, N, 1>;
  using Index = Eigen::Matrix<int, N, 1>;

  /// step_ from the damped normal equations at x_ with the held variables fixed. False when the
  /// damped matrix is not positive definite.
  bool computeStep(double mu) {
    // Fixed: the held variables (displacement 0) and those a previous round found to cross a
    // bound (displacement to the bound). The free ones solve the damped system given those
    // displacements, compacted to a free × free system.
    const int n = size();
    fixed_ = held_;
    displacement_.setZero();
    step_.setZero();
    for (int round = 0; round < kMaxBoundRounds; ++round) {
      int n_free = 0;
      for (int i = 0; i < n; ++i)
        if (!fixed_[i]) free_index_[n_free++] = i;
      if (n_free == 0) break;
      A_free_.resize(n_free, n_free);
      rhs_free_.resize(n_free);
      for (int a = 0; a < n_free; ++a) {
        const int i = free_index_[a];
        for (int b = a; b < n_free; ++b) A_free_(b, a) = H_(free_index_[b], i);  // lower triangle
        A_free_(a, a) += mu * H_(i, i);
        double r = -g_[i];
        if (round > 0)
          for (int j = 0; j < n; ++j)
            if (displacement_[j] != 0.0) r -= H_(i, j) * displacement_[j];
        rhs_free_[a] = r;
      }
      llt_.compute(A_free_);
      if (llt_.info() != Eigen::Success) return false;
      llt_.solveInPlace(rhs_free_);
      bool crossed = false;
      step_ = displacement_;
      for (int a = 0; a < n_free; ++a) {
        const int i = free_index_[a];
        step_[i] = rhs_free_[a];
        const double target = x_[i] + step_[i];
        if (target < lower_[i] || target > upper_[i]) {
          fixed_[i] = 1;
          displacement_[i] = (target < lower_[i] ? lower_[i] : upper_[i]) - x_[i];
          crossed = true;
        }
      }
      if (!crossed) break;
    }
    return true;
  }

  Vec lower_, upper_;
  LmSettings settings_;
  Mat H_;
  Vec g_, step_, x_, x_try_, displacement_;
  FreeMat A_free_;
  FreeVec rhs_free_;
  Flags held_, fixed_;
  Index free_index_;
  Eigen::LLT<FreeMat, Eigen::Lower> llt_;
};

}  // namespace mmmsim::solve

#include "mmmsim/converters/adapt/limit_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pentadiagonal.hpp"

namespace mmmsim::adapt {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The QP of one joint, min ½‖y − q‖² s.t. l ≤ A y ≤ u, with the rows of A in three blocks:
/// positions (n rows, y_k), steps (n − 1 rows, y_k − y_k−1) and scaled second differences
/// (n − 2 rows, α y_k−1 − (α + γ) y_k + γ y_k+1 with α = dt/dt0, γ = dt/dt1, dt the median step).
/// ADMM with over-relaxation and an adaptive penalty (one ρ, scaled per block by the block's
/// typical bound), the y-update a pentadiagonal solve factored once per ρ.
class JointQp {
 public:
  /// dt_s: the n − 1 steps [s]; bounds for one joint.
  void setUp(const std::vector<double>& dt_s, double v, double a, double max_step, double fraction, double lo,
             double hi) {
    n_ = static_cast<int>(dt_s.size()) + 1;
    std::vector<double> sorted = dt_s;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double dt = sorted[sorted.size() / 2];
    alpha_.assign(std::max(0, n_ - 2), 0.0);
    gamma_.assign(std::max(0, n_ - 2), 0.0);
    bound_v_.assign(n_ - 1, 0.0);
    bound_a_.assign(std::max(0, n_ - 2), 0.0);
    for (int k = 0; k + 1 < n_; ++k) bound_v_[k] = fraction * std::min(v * dt_s[k], max_step);
    for (int k = 0; k + 2 < n_; ++k) {
      alpha_[k] = dt / dt_s[k];
      gamma_[k] = dt / dt_s[k + 1];
      bound_a_[k] = fraction * a * 0.5 * (dt_s[k] + dt_s[k + 1]) * dt;
    }
    lo_ = lo;
    hi_ = hi;
    // Block weights: rows measured in units of their typical bound.
    const double typical_v = std::min(v * dt, max_step), typical_a = a * dt * dt;
    weight_p_ = 1.0 / (typical_v * typical_v);
    weight_v_ = 1.0 / (typical_v * typical_v);
    weight_a_ = 1.0 / (typical_a * typical_a);
  }

  /// Solves from the input q; writes y. Returns the iterations used; *converged: the tolerance met.
  int solve(const double* q, double* y_out, int max_iterations, double tolerance, double check_fraction,
            const std::vector<double>& timestamps_ms, double v, double a, double max_step, bool* converged) {
    const int n = n_;
    q_.assign(q, q + n);
    y_.assign(q, q + n);
    zp_.resize(n);
    zv_.resize(n - 1);
    za_.resize(std::max(0, n - 2));
    wp_.assign(n, 0.0);
    wv_.assign(n - 1, 0.0);
    wa_.assign(std::max(0, n - 2), 0.0);
    multiply(y_, ap_, av_, aa_);
    project(ap_, av_, aa_, zp_, zv_, za_);
    double rho = 0.1;
    factor(rho);
    *converged = false;
    const double relax = 1.6;
    int iteration = 0;
    for (; iteration < max_iterations; ++iteration) {
      // y = (I + ρ AᵀWA)⁻¹ (q + ρ AᵀW (z − w))
      for (int k = 0; k < n; ++k) tp_[k] = weight_p_ * (zp_[k] - wp_[k]);
      for (int k = 0; k + 1 < n; ++k) tv_[k] = weight_v_ * (zv_[k] - wv_[k]);
      for (int k = 0; k + 2 < n; ++k) ta_[k] = weight_a_ * (za_[k] - wa_[k]);
      transposeMultiply(tp_, tv_, ta_, rhs_);
      for (int k = 0; k < n; ++k) rhs_[k] = q_[k] + rho * rhs_[k];
      ldlt_.solve(rhs_);
      y_.swap(rhs_);
      multiply(y_, ap_, av_, aa_);
      // Relaxed z- and w-updates; residuals in the blocks' units.
      double primal = 0;
      relaxProject(ap_, zp_, wp_, lo_, hi_, nullptr, relax, weight_p_, tp_, primal);
      relaxProject(av_, zv_, wv_, 0, 0, &bound_v_, relax, weight_v_, tv_, primal);
      relaxProject(aa_, za_, wa_, 0, 0, &bound_a_, relax, weight_a_, ta_, primal);
      if ((iteration + 1) % 10 != 0) continue;
      transposeMultiply(tp_, tv_, ta_, rhs_);  // dual residual ρ AᵀW Δz [y units]
      double dual = 0;
      for (int k = 0; k < n; ++k) dual = std::max(dual, rho * std::abs(rhs_[k]));
      // Stop when the iterate meets the limits with room (clamped into the bounds) and the
      // z-change (dual residual, in y units after the ρ AᵀW scaling) is small against the deviation.
      double deviation = 1e-12;
      for (int k = 0; k < n; ++k) deviation = std::max(deviation, std::abs(y_[k] - q_[k]));
      if (dual <= tolerance * deviation) {
        clampInto(y_out);
        if (jointMeetsRateLimits(y_out, 1, timestamps_ms, v, a, check_fraction, max_step)) {
          *converged = true;
          return iteration + 1;
        }
      }
      if ((iteration + 1) % 50 == 0) {
        // Balance the residuals (OSQP's rule): ρ ← ρ·sqrt(primal_rel / dual_rel).
        const double primal_rel = std::sqrt(primal);
        const double dual_rel = dual / deviation;
        if (primal_rel > 0 && dual_rel > 0) {
          const double ratio = std::clamp(std::sqrt(primal_rel / dual_rel), 1e-3, 1e3);
          if (ratio > 5 || ratio < 0.2) {
            const double rho_new = rho * ratio;
            const double scale = rho / rho_new;
            for (double& w : wp_) w *= scale;
            for (double& w : wv_) w *= scale;
            for (double& w : wa_) w *= scale;
            rho = rho_new;
            factor(rho);
          }
        }
      }
    }
    clampInto(y_out);
    return iteration;
  }

 private:
  void clampInto(double* y_out) const {
    for (int k = 0; k < n_; ++k) y_out[k] = std::clamp(y_[k], lo_, hi_);
  }

  void factor(double rho) {
    const int n = n_;
    d0_.assign(n, 1.0 + rho * weight_p_);
    d1_.assign(n, 0.0);
    d2_.assign(n, 0.0);
    const double wv = rho * weight_v_, wa = rho * weight_a_;
    for (int k = 0; k + 1 < n; ++k) {  // row y_k+1 − y_k
      d0_[k] += wv;
      d0_[k + 1] += wv;
      d1_[k] -= wv;
    }
    for (int k = 0; k + 2 < n; ++k) {  // row α y_k − (α+γ) y_k+1 + γ y_k+2
      const double c0 = alpha_[k], c1 = -(alpha_[k] + gamma_[k]), c2 = gamma_[k];
      d0_[k] += wa * c0 * c0;
      d0_[k + 1] += wa * c1 * c1;
      d0_[k + 2] += wa * c2 * c2;
      d1_[k] += wa * c0 * c1;
      d1_[k + 1] += wa * c1 * c2;
      d2_[k] += wa * c0 * c2;
    }
    ldlt_.factor(d0_, d1_, d2_);
    tp_.resize(n);
    tv_.resize(n - 1);
    ta_.resize(std::max(0, n - 2));
    rhs_.resize(n);
  }

  void multiply(const std::vector<double>& y, std::vector<double>& p, std::vector<double>& v,
                std::vector<double>& a) const {
    const int n = n_;
    p.assign(y.begin(), y.end());
    v.resize(n - 1);
    a.resize(std::max(0, n - 2));
    for (int k = 0; k + 1 < n; ++k) v[k] = y[k + 1] - y[k];
    for (int k = 0; k + 2 < n; ++k) a[k] = alpha_[k] * y[k] - (alpha_[k] + gamma_[k]) * y[k + 1] + gamma_[k] * y[k + 2];
  }

  void transposeMultiply(const std::vector<double>& p, const std::vector<double>& v, const std::vector<double>& a,
                         std::vector<double>& out) const {
    const int n = n_;
    for (int k = 0; k < n; ++k) out[k] = p[k];
    for (int k = 0; k + 1 < n; ++k) {
      out[k] -= v[k];
      out[k + 1] += v[k];
    }
    for (int k = 0; k + 2 < n; ++k) {
      out[k] += alpha_[k] * a[k];
      out[k + 1] -= (alpha_[k] + gamma_[k]) * a[k];
      out[k + 2] += gamma_[k] * a[k];
    }
  }

  void project(const std::vector<double>& p, const std::vector<double>& v, const std::vector<double>& a,
               std::vector<double>& zp, std::vector<double>& zv, std::vector<double>& za) const {
    for (size_t k = 0; k < p.size(); ++k) zp[k] = std::clamp(p[k], lo_, hi_);
    for (size_t k = 0; k < v.size(); ++k) zv[k] = std::clamp(v[k], -bound_v_[k], bound_v_[k]);
    for (size_t k = 0; k < a.size(); ++k) za[k] = std::clamp(a[k], -bound_a_[k], bound_a_[k]);
  }

  /// One block's z- and w-update; writes weight·Δz into weighted_dz and accumulates the weighted
  /// squared primal residual (max over rows).
  static void relaxProject(const std::vector<double>& ay, std::vector<double>& z, std::vector<double>& w, double lo,
                           double hi, const std::vector<double>* symmetric_bound, double relax, double weight,
                           std::vector<double>& weighted_dz, double& primal) {
    const size_t m = ay.size();
    for (size_t k = 0; k < m; ++k) {
      const double relaxed = relax * ay[k] + (1 - relax) * z[k];
      const double b_lo = symmetric_bound ? -(*symmetric_bound)[k] : lo;
      const double b_hi = symmetric_bound ? (*symmetric_bound)[k] : hi;
      const double z_new = std::clamp(relaxed + w[k], b_lo, b_hi);
      w[k] += relaxed - z_new;
      const double r = ay[k] - z_new, dz = z_new - z[k];
      primal = std::max(primal, weight * r * r);
      weighted_dz[k] = weight * dz;
      z[k] = z_new;
    }
  }

  int n_ = 0;
  double lo_ = -kInf, hi_ = kInf;
  double weight_p_ = 1, weight_v_ = 1, weight_a_ = 1;
  std::vector<double> alpha_, gamma_, bound_v_, bound_a_;
  std::vector<double> q_, y_, zp_, zv_, za_, wp_, wv_, wa_, ap_, av_, aa_, tp_, tv_, ta_, rhs_;
  std::vector<double> d0_, d1_, d2_;
  detail::PentadiagonalLdlt ldlt_;
};

}  // namespace

PathMatrix smoothKeep(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                      const Eigen::VectorXd& lower, const Eigen::VectorXd& upper, const SmoothOptions& options,
                      SmoothReport* report) {
  requireValidPath(q, timestamps_ms, limits, "smoothKeep");
  const int n = static_cast<int>(q.rows()), nj = static_cast<int>(q.cols());
  if (lower.size() != nj || upper.size() != nj)
    throw std::invalid_argument("smoothKeep: bounds for " + std::to_string(lower.size()) + "/" +
                                std::to_string(upper.size()) + " joints, path has " + std::to_string(nj));
  for (int j = 0; j < nj; ++j)
    if (!(lower[j] <= upper[j])) throw std::invalid_argument("smoothKeep: lower > upper for joint " + std::to_string(j));
  if (!(options.limit_fraction > 0 && options.limit_fraction <= 1))
    throw std::invalid_argument("smoothKeep: limit_fraction must be in (0, 1]");
  if (options.max_iterations < 1 || options.max_attempts < 1 || !(options.tolerance > 0) || !(options.max_step > 0))
    throw std::invalid_argument("smoothKeep: max_iterations, max_attempts, tolerance and max_step must be > 0");

  SmoothReport local;
  SmoothReport& rep = report ? *report : local;
  rep = SmoothReport{};
  rep.max_deviation.assign(nj, 0.0);
  rep.rms_deviation.assign(nj, 0.0);
  rep.joint_iterations.assign(nj, 0);
  PathMatrix out = q;
  if (n < 2) {
    for (int j = 0; j < nj; ++j)
      if (q(0, j) < lower[j] || q(0, j) > upper[j]) out(0, j) = std::clamp(q(0, j), lower[j], upper[j]);
    rep.changed = out != q;
    return out;
  }

  std::vector<double> dt_s(n - 1);
  for (int k = 0; k + 1 < n; ++k) dt_s[k] = (timestamps_ms[k + 1] - timestamps_ms[k]) * 1e-3;
  std::vector<double> column(n), result(n);
  JointQp qp;
  for (int j = 0; j < nj; ++j) {
    for (int k = 0; k < n; ++k) column[k] = q(k, j);
    const double v = limits.velocity[j], a = limits.acceleration[j];
    const bool in_bounds = std::all_of(column.begin(), column.end(), [&](double x) { return x >= lower[j] && x <= upper[j]; });
    if (in_bounds && jointMeetsRateLimits(column.data(), 1, timestamps_ms, v, a, 1.0, options.max_step)) continue;
    double fraction = options.limit_fraction;
    bool accepted = false;
    for (int attempt = 0; attempt < options.max_attempts && !accepted; ++attempt, fraction *= 0.9) {
      qp.setUp(dt_s, v, a, options.max_step, fraction, lower[j], upper[j]);
      bool converged = false;
      // Stop once the iterate has at least half the slack to spare.
      const double check_fraction = 0.5 * (1 + fraction);
      const int iterations = qp.solve(column.data(), result.data(), options.max_iterations, options.tolerance,
                                      check_fraction, timestamps_ms, v, a, options.max_step, &converged);
      rep.joint_iterations[j] += iterations;
      rep.iterations += iterations;
      if (!jointMeetsRateLimits(result.data(), 1, timestamps_ms, v, a, 1.0, options.max_step)) continue;
      accepted = true;
      if (!converged) rep.converged = false;
    }
    if (!accepted)
      throw std::runtime_error("smoothKeep: joint " + std::to_string(j) + " still exceeds a rate limit after " +
                               std::to_string(options.max_attempts) + " attempts");
    double sum_sq = 0, max_dev = 0;
    for (int k = 0; k < n; ++k) {
      out(k, j) = result[k];
      const double d = result[k] - column[k];
      sum_sq += d * d;
      max_dev = std::max(max_dev, std::abs(d));
    }
    rep.max_deviation[j] = max_dev;
    rep.rms_deviation[j] = std::sqrt(sum_sq / n);
    rep.changed = true;
  }
  return out;
}

}  // namespace mmmsim::adapt

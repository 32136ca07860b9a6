#include "path_plan.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mmmsim::adapt::detail {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// |q'| below this [rad or m per frame] counts as "the joint does not move here".
constexpr double kStillSlope = 1e-12;

/// Constraints at one grid point on x = ṡ² [frames²/s²] and u = s̈ [frames/s²]: x ≤ x_cap and,
/// per row, |p·u + c·x| ≤ a, kept as u ∈ [κx − r, κx + r] with r = a/|p|, κ = −c/p.
struct PointConstraints {
  double x_cap = kInf;
  int rows = 0;
  std::vector<double> r, kappa;

  /// u_lo(x) − u_hi(x) = max(κx − r) − min(κx + r) (> 0: no admissible s̈ at this x) and its slope.
  double gap(double x, double* slope) const {
    double hi = -kInf, lo = kInf, k_hi = 0, k_lo = 0;
    for (int i = 0; i < rows; ++i) {
      const double a = kappa[i] * x - r[i], b = kappa[i] * x + r[i];
      if (a > hi) hi = a, k_hi = kappa[i];
      if (b < lo) lo = b, k_lo = kappa[i];
    }
    *slope = k_hi - k_lo;
    return hi - lo;
  }
  double uHigh(double x) const {
    double v = kInf;
    for (int i = 0; i < rows; ++i) v = std::min(v, kappa[i] * x + r[i]);
    return v;
  }
  /// Largest x ≤ x_start with u_lo(x) ≤ u_hi(x): Newton from the right on the convex
  /// piecewise-linear gap (each step lands on the root of the active piece, never left of the root).
  double largestAdmissible(double x_start) const {
    double x = x_start;
    if (rows < 2 || !(x > 0)) return x;
    double r_scale = 0;
    for (int i = 0; i < rows; ++i) r_scale = std::max(r_scale, r[i]);
    for (int iteration = 0; iteration < 100; ++iteration) {
      double slope = 0;
      const double g = gap(x, &slope);
      if (g <= 1e-12 * r_scale) return x;
      if (!(slope > 0) || !std::isfinite(x)) {
        // Unbounded start or degenerate slope: bisect on [0, x] (gap(0) < 0).
        double lo = 0, hi = std::isfinite(x) ? x : 1e300;
        for (int b = 0; b < 200 && hi - lo > 1e-15 * hi; ++b) {
          const double mid = std::isfinite(hi) && hi < 1e299 ? 0.5 * (lo + hi) : std::sqrt(std::max(lo, 1.0) * hi);
          double sl = 0;
          (gap(mid, &sl) <= 0 ? lo : hi) = mid;
        }
        return lo;
      }
      const double next = x - g / slope;
      x = next < x ? std::max(next, 0.0) : x * (1 - 1e-12);
    }
    return x;
  }
};

/// Builds the constraints of the grid points from the path, the limits and the input's speed.
class ConstraintBuilder {
 public:
  ConstraintBuilder(const PchipPath& path, const RateLimits& limits, const std::vector<double>& input_dt_s,
                    double fraction, double max_velocity_from_jump)
      : path_(path), input_dt_s_(input_dt_s), d1_(path.joints()), d2_(path.joints()), d1_end_(path.joints()),
        d2_end_(path.joints()) {
    const int nj = path.joints();
    v_.resize(nj);
    a_.resize(nj);
    for (int j = 0; j < nj; ++j) {
      v_[j] = fraction * std::min(limits.velocity[j], max_velocity_from_jump);
      a_[j] = fraction * limits.acceleration[j];
    }
  }

  /// The constraints on (x_i, u_i) at point i: the input's speed and the velocity limits at s_i,
  /// the acceleration limits at both ends of the interval [s_i, s_i+1] (at the end x_i+1 = x_i + 2Δu_i,
  /// so |p u + c x| ≤ a there reads |(p + 2Δc) u + c x_i| ≤ a: a row of the same form).
  void build(const Grid& grid, int i, PointConstraints& out) {
    const int nj = path_.joints();
    const int k = grid.interval[i];
    const bool last = i + 1 == grid.size();
    path_.derivatives(k, last ? 1.0 : grid.u[i], d1_.data(), d2_.data());
    double dt = input_dt_s_[k];
    if (grid.u[i] == 0.0 && k > 0) dt = std::max(dt, input_dt_s_[k - 1]);
    out.x_cap = 1.0 / (dt * dt);  // never faster along the path than the input
    out.rows = 0;
    if (static_cast<int>(out.r.size()) < 2 * nj) {
      out.r.resize(2 * nj);
      out.kappa.resize(2 * nj);
    }
    for (int j = 0; j < nj; ++j) {
      const double ap = std::abs(d1_[j]);
      if (ap > kStillSlope && std::isfinite(v_[j])) out.x_cap = std::min(out.x_cap, (v_[j] / ap) * (v_[j] / ap));
    }
    if (last) {
      for (int j = 0; j < nj; ++j)
        if (std::isfinite(a_[j]) && d2_[j] != 0) out.x_cap = std::min(out.x_cap, a_[j] / std::abs(d2_[j]));
      return;
    }
    const double two_delta = 2 * grid.delta[i];
    const double u_end = grid.interval[i + 1] == k ? grid.u[i + 1] : 1.0;
    path_.derivatives(k, u_end, d1_end_.data(), d2_end_.data());
    for (int j = 0; j < nj; ++j) {
      if (!std::isfinite(a_[j])) continue;
      for (int end = 0; end < 2; ++end) {
        const double c = end ? d2_end_[j] : d2_[j];
        const double p = end ? d1_end_[j] + two_delta * d2_end_[j] : d1_[j];
        if (std::abs(p) <= kStillSlope) {
          if (c != 0) out.x_cap = std::min(out.x_cap, a_[j] / std::abs(c));
          continue;
        }
        out.r[out.rows] = a_[j] / std::abs(p);
        out.kappa[out.rows] = -c / p;
        ++out.rows;
      }
    }
  }

 private:
  const PchipPath& path_;
  const std::vector<double>& input_dt_s_;
  std::vector<double> v_, a_;
  std::vector<double> d1_, d2_, d1_end_, d2_end_;
};

}  // namespace

void planOnGrid(const Grid& grid, const PchipPath& path, const RateLimits& limits,
                const std::vector<double>& input_dt_s, double fraction, double max_velocity, Plan& plan) {
  ConstraintBuilder builder(path, limits, input_dt_s, fraction, max_velocity);
  const int g = grid.size();
  PointConstraints c;
  std::vector<double> beta(g);
  // Backward pass: beta_i = sup of the set of x at point i from which the end is reachable.
  builder.build(grid, g - 1, c);
  beta[g - 1] = c.largestAdmissible(c.x_cap);
  for (int i = g - 2; i >= 0; --i) {
    builder.build(grid, i, c);
    const double two_delta = 2 * grid.delta[i];
    double x_max = c.x_cap;
    for (int row = 0; row < c.rows; ++row) {
      const double gamma = 1 + two_delta * c.kappa[row];
      // x + 2Δ·u_lo(x) ≤ beta_i+1 (decelerating hard enough) and x + 2Δ·u_hi(x) ≥ 0.
      if (gamma > 0) x_max = std::min(x_max, (beta[i + 1] + two_delta * c.r[row]) / gamma);
      if (gamma < 0) x_max = std::min(x_max, two_delta * c.r[row] / -gamma);
    }
    beta[i] = c.largestAdmissible(x_max);
    if (!(beta[i] > 0) && !(beta[i + 1] > 0))
      throw std::runtime_error("retimeStretch: the path admits no motion at frame " + std::to_string(grid.interval[i]));
  }
  // Forward pass: the largest admissible s̈ that keeps the end reachable.
  plan.x.assign(g, 0.0);
  plan.u.assign(g, 0.0);
  plan.t.assign(g, 0.0);
  plan.x[0] = beta[0];
  for (int i = 0; i + 1 < g; ++i) {
    builder.build(grid, i, c);
    const double two_delta = 2 * grid.delta[i];
    const double x = plan.x[i];
    const double u = std::min(c.uHigh(x), (beta[i + 1] - x) / two_delta);
    const double x_next = std::clamp(x + two_delta * u, 0.0, beta[i + 1]);
    plan.u[i] = (x_next - x) / two_delta;
    plan.x[i + 1] = x_next;
    const double speed_sum = std::sqrt(x) + std::sqrt(x_next);
    if (!(speed_sum > 0))
      throw std::runtime_error("retimeStretch: the plan stops at frame " + std::to_string(grid.interval[i]));
    plan.t[i + 1] = plan.t[i] + two_delta / speed_sum;
  }
}

/// Time [s, plan time] at which the plan passes s (s within [s_i, s_i+1] of point i).
double timeAt(const Grid& grid, const Plan& plan, double s) {
  const int g = grid.size();
  int lo = 0, hi = g - 1;  // largest i with s_i ≤ s
  while (hi - lo > 1) {
    const int mid = (lo + hi) / 2;
    (grid.s(mid) <= s ? lo : hi) = mid;
  }
  if (lo == g - 1) return plan.t[g - 1];
  const double ds = std::max(0.0, s - grid.s(lo));
  const double root = std::sqrt(plan.x[lo]) + std::sqrt(std::max(0.0, plan.x[lo] + 2 * plan.u[lo] * ds));
  return plan.t[lo] + (root > 0 ? 2 * ds / root : 0.0);
}

}  // namespace mmmsim::adapt::detail

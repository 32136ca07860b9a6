#include "mmmsim/converters/adapt/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "pchip_path.hpp"

namespace mmmsim::adapt {

namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// |q'| below this [rad or m per frame] counts as "the joint does not move here".
constexpr double kStillSlope = 1e-12;

/// The s grid: input intervals k subdivided into m_k equal steps, plus the end point s = N − 1.
struct Grid {
  std::vector<int> interval;   ///< input interval of each point (the last point: N − 2, at u = 1)
  std::vector<double> u;       ///< position in that interval, [0, 1)
  std::vector<double> delta;   ///< Δs to the next point (0 for the last)

  int size() const { return static_cast<int>(u.size()); }
  double s(int i) const { return interval[i] + u[i]; }

  void build(const std::vector<int>& steps_per_interval) {
    interval.clear();
    u.clear();
    delta.clear();
    const int intervals = static_cast<int>(steps_per_interval.size());
    for (int k = 0; k < intervals; ++k) {
      const int m = steps_per_interval[k];
      for (int i = 0; i < m; ++i) {
        interval.push_back(k);
        u.push_back(static_cast<double>(i) / m);
        delta.push_back(1.0 / m);
      }
    }
    interval.push_back(intervals - 1);
    u.push_back(1.0);
    delta.push_back(0.0);
  }
};

/// Constraints at one grid point on x = ṡ² [frames²/s²] and u = s̈ [frames/s²]: x ≤ x_cap and,
/// per row, |p·u + c·x| ≤ a, kept as u ∈ [κx − r, κx + r] with r = a/|p|, κ = −c/p.
struct PointConstraints {
  double x_cap = kInf;
  int rows = 0;
  std::vector<double> r, kappa;

  /// u_hi(x) − u_lo(x) < 0 measure: max(κx − r) − min(κx + r) and its slope at x.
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
  ConstraintBuilder(const detail::PchipPath& path, const RateLimits& limits, const std::vector<double>& input_dt_s,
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
  const detail::PchipPath& path_;
  const std::vector<double>& input_dt_s_;
  std::vector<double> v_, a_;
  std::vector<double> d1_, d2_, d1_end_, d2_end_;
};

/// One time-optimal plan on a grid: x_i = ṡ², u_i = s̈ on [s_i, s_i+1], t_i [s] at the points.
struct Plan {
  std::vector<double> x, u, t;
};

void planOnGrid(const Grid& grid, ConstraintBuilder& builder, Plan& plan) {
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

void validateOptions(const RetimeOptions& o) {
  if (!(o.limit_fraction > 0 && o.limit_fraction <= 1))
    throw std::invalid_argument("retimeStretch: limit_fraction must be in (0, 1]");
  if (!(o.segment_s > 0)) throw std::invalid_argument("retimeStretch: segment_s must be > 0");
  if (!(o.max_step > 0)) throw std::invalid_argument("retimeStretch: max_step must be > 0");
  if (o.max_attempts < 1) throw std::invalid_argument("retimeStretch: max_attempts must be ≥ 1");
  if (!(o.grid_steps_per_frame >= 1 && o.grid_steps_per_frame <= 64))
    throw std::invalid_argument("retimeStretch: grid_steps_per_frame must be in [1, 64]");
}

}  // namespace

TimedPath retimeStretch(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                        const RetimeOptions& options, RetimeReport* report) {
  requireValidPath(q, timestamps_ms, limits, "retimeStretch");
  validateOptions(options);
  const int n = static_cast<int>(q.rows()), nj = static_cast<int>(q.cols());
  RetimeReport local;
  RetimeReport& rep = report ? *report : local;
  rep = RetimeReport{};
  rep.input_frames = n;
  rep.input_duration_s = n > 0 ? (timestamps_ms.back() - timestamps_ms.front()) * 1e-3 : 0.0;
  const auto segmentCount = [&] {
    return std::max(1, static_cast<int>(std::ceil(rep.input_duration_s / options.segment_s - 1e-9)));
  };

  if (n < 2 || (timestampsRegular(timestamps_ms) && meetsRateLimits(q, timestamps_ms, limits, 1.0, options.max_step))) {
    rep.output_frames = n;
    rep.output_duration_s = rep.input_duration_s;
    rep.segment_stretch.assign(segmentCount(), 1.0);
    return TimedPath{q, timestamps_ms};
  }

  const double h_ms = medianStepMs(timestamps_ms);
  const double h_s = h_ms * 1e-3;
  std::vector<double> input_dt_s(n - 1);
  for (int k = 0; k + 1 < n; ++k) input_dt_s[k] = (timestamps_ms[k + 1] - timestamps_ms[k]) * 1e-3;
  const detail::PchipPath path(q);

  // Initial subdivision: an interval takes at least max_j |Δq_j| / v_j and at least its input
  // time; grid_steps_per_frame steps per output frame of that. Refined below from the plan's times.
  std::vector<int> steps(n - 1, 1);
  for (int k = 0; k + 1 < n; ++k) {
    double t_min = 0;
    for (int j = 0; j < nj; ++j) {
      const double v = std::min(limits.velocity[j], options.max_step / h_s);
      t_min = std::max(t_min, std::abs(q(k + 1, j) - q(k, j)) / v);
    }
    t_min = std::max(t_min, input_dt_s[k]);  // never faster than the input
    steps[k] = std::clamp(static_cast<int>(std::ceil(t_min / h_s * options.grid_steps_per_frame - 1e-9)), 1, 100000);
  }

  double fraction = options.limit_fraction;
  Grid grid;
  Plan plan;
  TimedPath out;
  for (int attempt = 1; attempt <= options.max_attempts; ++attempt, fraction *= 0.9) {
    ConstraintBuilder builder(path, limits, input_dt_s, fraction, options.max_step / h_s);
    for (int round = 0; round < 3; ++round) {
      grid.build(steps);
      planOnGrid(grid, builder, plan);
      // Refine: at most 1/grid_steps_per_frame of an output frame period of plan time per grid step.
      bool refined = false;
      int i = 0;
      for (int k = 0; k + 1 < n; ++k) {
        const double tau = plan.t[i + steps[k]] - plan.t[i];
        i += steps[k];
        const int wanted = std::min(100000, static_cast<int>(std::ceil(tau / h_s * options.grid_steps_per_frame - 1e-9)));
        if (wanted > steps[k] + steps[k] / 4) {
          steps[k] = wanted;
          refined = true;
        }
      }
      if (!refined) break;
    }

    // Sample at the output period; stretch the plan uniformly (≥ 1) so the end lands on a frame.
    const double plan_s = plan.t.back();
    const int frames_out = std::max(2, static_cast<int>(std::ceil(plan_s / h_s - 1e-9)) + 1);
    const double scale = (frames_out - 1) * h_s / plan_s;
    out.q.resize(frames_out, nj);
    out.timestamps_ms.resize(frames_out);
    int i = 0;
    for (int f = 0; f < frames_out; ++f) {
      out.timestamps_ms[f] = timestamps_ms.front() + f * h_ms;
      double s;
      if (f == frames_out - 1) {
        s = n - 1;
      } else {
        const double tau = f * h_s / scale;
        while (i + 2 < grid.size() && plan.t[i + 1] <= tau) ++i;
        const double dtau = tau - plan.t[i];
        s = std::clamp(grid.s(i) + std::sqrt(plan.x[i]) * dtau + 0.5 * plan.u[i] * dtau * dtau, grid.s(i),
                       grid.s(i + 1));
      }
      path.evaluate(s, out.q.data() + static_cast<long>(f) * nj);
    }
    rep.attempts = attempt;
    if (!meetsRateLimits(out.q, out.timestamps_ms, limits, 1.0, options.max_step)) continue;

    rep.retimed = true;
    rep.limit_fraction_used = fraction;
    rep.grid_points = grid.size();
    rep.output_frames = frames_out;
    rep.output_duration_s = (frames_out - 1) * h_s;
    rep.stretch = rep.input_duration_s > 0 ? rep.output_duration_s / rep.input_duration_s : 1.0;
    // Per input segment [k·seg, (k+1)·seg): the s range it covers, the output time spent in it.
    const int segments = segmentCount();
    rep.segment_stretch.resize(segments);
    int frame = 0;
    const auto sAtInputTime = [&](double t_s) {
      const double t_ms = timestamps_ms.front() + t_s * 1e3;
      while (frame + 2 < n && timestamps_ms[frame + 1] <= t_ms) ++frame;
      const double w = (t_ms - timestamps_ms[frame]) / (timestamps_ms[frame + 1] - timestamps_ms[frame]);
      return frame + std::clamp(w, 0.0, 1.0);
    };
    for (int sgm = 0; sgm < segments; ++sgm) {
      const double t_end = std::min(rep.input_duration_s, (sgm + 1) * options.segment_s);
      const double t_start = sgm * options.segment_s;
      const double out_start = scale * timeAt(grid, plan, sAtInputTime(t_start));
      const double out_end = sgm + 1 == segments ? scale * plan_s : scale * timeAt(grid, plan, sAtInputTime(t_end));
      rep.segment_stretch[sgm] = t_end > t_start ? (out_end - out_start) / (t_end - t_start) : 1.0;
    }
    return out;
  }
  throw std::runtime_error("retimeStretch: the re-timed path still exceeds a rate limit after " +
                           std::to_string(options.max_attempts) + " plans (last planning fraction " +
                           std::to_string(fraction / 0.9) + ")");
}

}  // namespace mmmsim::adapt

#include "mmmsim/converters/adapt/limit_smoother.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "window_projection.hpp"

namespace mmmsim::adapt {

namespace {

/// A window of frames [first, last) and how far it grows on each side when its optimum pushes
/// against the frames held outside it.
struct Window {
  int first, last, grow_left, grow_right;
};

/// The joint's rows at `fraction` of its limits (see window_projection.hpp).
void setUpRows(detail::JointRows& jr, const std::vector<double>& dt_s, double v, double a, double max_step,
               double fraction) {
  const int n = jr.n;
  std::vector<double> sorted = dt_s;
  std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
  const double dt = sorted[sorted.size() / 2];
  jr.step_bound.resize(n - 1);
  jr.alpha.resize(std::max(0, n - 2));
  jr.gamma.resize(std::max(0, n - 2));
  jr.accel_bound.resize(std::max(0, n - 2));
  for (int k = 0; k + 1 < n; ++k) jr.step_bound[k] = fraction * std::min(v * dt_s[k], max_step);
  for (int k = 0; k + 2 < n; ++k) {
    jr.alpha[k] = dt / dt_s[k];
    jr.gamma[k] = dt / dt_s[k + 1];
    jr.accel_bound[k] = fraction * a * 0.5 * (dt_s[k] + dt_s[k + 1]) * dt;
  }
  jr.scale = fraction * std::min(v * dt, max_step);
}

/// Frames touched by a row that the input violates at the full limits (the checker's view).
std::vector<char> violatedFrames(const std::vector<double>& y, const std::vector<double>& dt_s, double v, double a,
                                 double max_step, double lo, double hi) {
  const int n = static_cast<int>(y.size());
  std::vector<char> bad(n, 0);
  for (int k = 0; k < n; ++k)
    if (y[k] < lo || y[k] > hi) bad[k] = 1;
  for (int k = 0; k + 1 < n; ++k) {
    const double step = y[k + 1] - y[k];
    if (std::abs(step) > max_step || std::abs(step) / dt_s[k] > v) bad[k] = bad[k + 1] = 1;
  }
  for (int k = 0; k + 2 < n; ++k) {
    const double v0 = (y[k + 1] - y[k]) / dt_s[k], v1 = (y[k + 2] - y[k + 1]) / dt_s[k + 1];
    if (std::abs(v1 - v0) / (0.5 * (dt_s[k] + dt_s[k + 1])) > a) bad[k] = bad[k + 1] = bad[k + 2] = 1;
  }
  return bad;
}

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
  detail::WindowProjection solver;
  detail::JointRows jr;
  jr.n = n;
  for (int j = 0; j < nj; ++j) {
    for (int k = 0; k < n; ++k) column[k] = q(k, j);
    const double v = limits.velocity[j], a = limits.acceleration[j];
    const std::vector<char> bad = violatedFrames(column, dt_s, v, a, options.max_step, lower[j], upper[j]);
    if (std::find(bad.begin(), bad.end(), 1) == bad.end()) continue;
    jr.q = column.data();
    jr.lo = lower[j];
    jr.hi = upper[j];
    // Initial margin around the violations: 8 × the time to brake from v at a, in frames (on the
    // benchmark's everywhere-too-fast path 2× left most windows infeasible at first, 16× merged
    // them into one slow whole-trajectory solve; 8× was the fastest of 2, 4, 8, 16, 32).
    const double dt_median = medianStepMs(timestamps_ms) * 1e-3;
    const int margin = 5 + static_cast<int>(std::ceil(8 * v / a / dt_median));
    double fraction = options.limit_fraction;
    bool accepted = false;
    for (int attempt = 0; attempt < options.max_attempts && !accepted; ++attempt, fraction *= 0.9) {
      setUpRows(jr, dt_s, v, a, options.max_step, fraction);
      std::vector<Window> windows;
      for (int k = 0; k < n; ++k) {
        if (!bad[k]) continue;
        const int first = std::max(0, k - margin), last = std::min(n, k + 1 + margin);
        if (!windows.empty() && first <= windows.back().last)
          windows.back().last = last;
        else
          windows.push_back({first, last, margin, margin});
      }
      result = column;
      bool all_converged = true;
      for (size_t w = 0; w < windows.size(); ++w) {
        for (int round = 0;; ++round) {
          Window& win = windows[w];
          const detail::WindowResult r =
              solver.solve(jr, win.first, win.last, result.data(), options.max_iterations, options.tolerance);
          rep.joint_iterations[j] += r.iterations;
          rep.iterations += r.iterations;
          const bool whole = win.first == 0 && win.last == n;
          const bool grow_left = win.first > 0 && (r.left_active || !r.converged);
          const bool grow_right = win.last < n && (r.right_active || !r.converged);
          if ((!grow_left && !grow_right) || whole || round >= 40) {
            if (!r.converged) all_converged = false;
            break;
          }
          if (r.infeasible) {  // more room on both sides at once
            win.grow_left *= 2;
            win.grow_right *= 2;
          }
          if (grow_left) {
            win.first = std::max(0, win.first - win.grow_left);
            win.grow_left *= 2;
          }
          if (grow_right) {
            win.last = std::min(n, win.last + win.grow_right);
            win.grow_right *= 2;
          }
          // Merge with the neighbours it now reaches (an earlier one is solved again as part of it).
          while (w > 0 && windows[w - 1].last >= windows[w].first) {
            windows[w - 1].last = windows[w].last;
            windows[w - 1].grow_right = windows[w].grow_right;
            windows.erase(windows.begin() + static_cast<long>(w));
            --w;
            for (int k = windows[w].first; k < windows[w].last; ++k) result[k] = column[k];
          }
          while (w + 1 < windows.size() && windows[w + 1].first <= windows[w].last) {
            windows[w].last = std::max(windows[w].last, windows[w + 1].last);
            windows[w].grow_right = windows[w + 1].grow_right;
            windows.erase(windows.begin() + static_cast<long>(w) + 1);
          }
        }
      }
      for (int k = 0; k < n; ++k) result[k] = std::clamp(result[k], lower[j], upper[j]);
      if (!jointMeetsRateLimits(result.data(), 1, timestamps_ms, v, a, 1.0, options.max_step)) continue;
      accepted = true;
      if (!all_converged) rep.converged = false;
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

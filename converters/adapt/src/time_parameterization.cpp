#include "mmmsim/converters/adapt/time_parameterization.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "path_plan.hpp"
#include "pchip_path.hpp"

namespace mmmsim::adapt {

using detail::Grid;
using detail::Plan;

namespace {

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
    std::vector<double> identity(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) identity[static_cast<size_t>(k)] = k;
    return TimedPath{q, timestamps_ms, identity};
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
    for (int round = 0; round < 3; ++round) {
      grid.build(steps);
      detail::planOnGrid(grid, path, limits, input_dt_s, fraction, options.max_step / h_s, plan);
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
    out.path_s.resize(frames_out);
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
      out.path_s[static_cast<size_t>(f)] = s;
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
      const double out_start = scale * detail::timeAt(grid, plan, sAtInputTime(t_start));
      const double out_end = sgm + 1 == segments ? scale * plan_s : scale * detail::timeAt(grid, plan, sAtInputTime(t_end));
      rep.segment_stretch[sgm] = t_end > t_start ? (out_end - out_start) / (t_end - t_start) : 1.0;
    }
    return out;
  }
  throw std::runtime_error("retimeStretch: the re-timed path still exceeds a rate limit after " +
                           std::to_string(options.max_attempts) + " plans (last planning fraction " +
                           std::to_string(fraction / 0.9) + ")");
}

TimedPath stretchUniformly(const PathMatrix& q, const std::vector<double>& timestamps_ms, double factor) {
  if (!(factor >= 1) || !std::isfinite(factor)) throw std::invalid_argument("stretchUniformly: factor must be a finite number ≥ 1");
  requireValidSamples(q, timestamps_ms, "stretchUniformly");
  const int n = static_cast<int>(q.rows()), nj = static_cast<int>(q.cols());
  if (n < 2) throw std::invalid_argument("stretchUniformly: needs ≥ 2 frames");
  const double h_ms = medianStepMs(timestamps_ms);
  const double span_ms = timestamps_ms.back() - timestamps_ms.front();
  const int frames_out = std::max(2, static_cast<int>(std::ceil(span_ms * factor / h_ms - 1e-9)) + 1);
  const detail::PchipPath path(q);
  TimedPath out;
  out.q.resize(frames_out, nj);
  out.timestamps_ms.resize(frames_out);
  out.path_s.resize(frames_out);
  int k = 0;
  for (int f = 0; f < frames_out; ++f) {
    out.timestamps_ms[f] = timestamps_ms.front() + f * h_ms;
    // the input time this frame shows, then its place between the input's samples
    const double t_in_ms = timestamps_ms.front() + span_ms * f / (frames_out - 1);
    while (k + 2 < n && timestamps_ms[k + 1] <= t_in_ms) ++k;
    const double s = f == frames_out - 1 ? n - 1 : k + std::clamp((t_in_ms - timestamps_ms[k]) / (timestamps_ms[k + 1] - timestamps_ms[k]), 0.0, 1.0);
    path.evaluate(s, out.q.data() + static_cast<long>(f) * nj);
    out.path_s[static_cast<size_t>(f)] = s;
  }
  return out;
}

}  // namespace mmmsim::adapt

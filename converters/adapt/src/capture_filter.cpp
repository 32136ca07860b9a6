#include "mmmsim/converters/adapt/capture_filter.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "butterworth.hpp"
#include "joint_filters.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::adapt {
namespace {

void checkOptions(const FilterOptions& options) {
  if (!std::isfinite(options.cutoff_hz) || options.cutoff_hz < 0)
    throw UsageError(fmt::format("capture filter: cutoff {} Hz must be a finite number ≥ 0 (0 = off)", options.cutoff_hz));
  if (options.order < 1 || options.order > 16)
    throw UsageError(fmt::format("capture filter: order {} is outside 1…16", options.order));
}

double checkTiming(const Motion& mmm, int order) {
  const int n = mmm.frameCount();
  const int pad = 3 * (order + 1), min_frames = pad + 1;  // = SosFilter::minPad(), minFrames()
  if (n < min_frames)
    throw InputError(fmt::format("capture filter: the motion has {} frames; an order-{} zero-phase filter needs at least {} "
                                 "(at least {} frames of padding at each end, plus one)",
                                 n, order, min_frames, pad));
  const TimingInfo timing = timingOf(mmm);
  if (timing.rate_hz <= 0 || timing.min_step_ms <= 0)
    throw InputError(fmt::format("capture filter: timestamps are not strictly increasing (smallest step {} ms)", timing.min_step_ms));
  if (!timing.regular) {
    const double median_ms = 1000.0 / timing.rate_hz;
    const double worst_ms = std::abs(timing.max_step_ms - median_ms) >= std::abs(timing.min_step_ms - median_ms)
                                ? timing.max_step_ms
                                : timing.min_step_ms;
    throw InputError(fmt::format("capture filter: timestamps are irregular: median step {:.6g} ms, worst step {:.6g} ms "
                                 "(more than 1 % off); resample the motion first",
                                 median_ms, worst_ms));
  }
  return timing.rate_hz;
}

void checkFinite(const Motion& mmm) {
  const double* v = mmm.frames.data();  // row-major: frame f, component i at f·dof + i
  const Eigen::Index size = mmm.frames.size();
  for (Eigen::Index k = 0; k < size; ++k) {
    if (std::isfinite(v[k])) continue;
    const int f = static_cast<int>(k / mmm.dof()), i = static_cast<int>(k % mmm.dof());
    throw InputError(fmt::format("capture filter: frame {} (t = {} ms), {}: value {} is not finite", f, mmm.timestamps_ms[f],
                                 mmm.layout->componentName(i), v[k]));
  }
}

}  // namespace

Motion filterMmmMotion(const Motion& mmm, const FilterOptions& options, FilterReport* report) {
  if (!mmm.layout) throw std::invalid_argument("filterMmmMotion: the motion has no layout");
  checkOptions(options);
  FilterReport rep;
  rep.frames = mmm.frameCount();
  rep.order = options.order;
  rep.cutoff_hz = options.cutoff_hz;
  if (options.cutoff_hz == 0) {
    rep.sample_rate_hz = timingOf(mmm).rate_hz;
    for (const JointSpec& spec : mmm.layout->joints()) rep.max_change_per_joint.emplace_back(spec.name, 0.0);
    if (report) *report = std::move(rep);
    return mmm;
  }
  const double rate_hz = checkTiming(mmm, options.order);
  if (options.cutoff_hz >= 0.5 * rate_hz)
    throw UsageError(fmt::format("capture filter: cutoff {:.6g} Hz is at or above the Nyquist frequency {:.6g} Hz of this {:.6g} Hz motion",
                                 options.cutoff_hz, 0.5 * rate_hz, rate_hz));
  checkFinite(mmm);
  const detail::SosFilter filter = detail::designZeroPhaseLowpass(options.order, options.cutoff_hz, rate_hz);

  const int n = mmm.frameCount();
  detail::ChannelSet channels(*mmm.layout, n);
  channels.load(mmm);
  channels.filter(filter);
  Motion out = mmm;
  std::vector<std::uint8_t> changed;
  const std::vector<double> max_change = channels.store(mmm, out, changed);
  for (size_t j = 0; j < max_change.size(); ++j) rep.max_change_per_joint.emplace_back(mmm.layout->joints()[j].name, max_change[j]);
  for (std::uint8_t c : changed) rep.frames_changed += c;
  rep.applied = true;
  rep.sample_rate_hz = rate_hz;
  rep.pad_frames = filter.padFor(n);
  if (report) *report = std::move(rep);
  return out;
}

}  // namespace mmmsim::adapt

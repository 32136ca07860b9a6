#include "adapt_steps.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mmmsim/validate/report.hpp"
#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::adapt {
namespace {

std::string subjectOf(const validate::Violation& v, const validate::CheckInput& in) {
  if (v.geom_a >= 0) return validate::geomName(*in.model, v.geom_a) + " / " + validate::geomName(*in.model, v.geom_b);
  if (v.site >= 0) return validate::siteName(*in.model, v.site);
  return validate::jointNameOf(v, *in.trajectory);
}

}  // namespace

Motion toMotion(const validate::Trajectory& binding, const LayoutPtr& layout, const FrameMatrix& q, const std::vector<double>& t_ms) {
  Motion m(layout, static_cast<int>(q.rows()));
  m.timestamps_ms = t_ms;
  for (int k = 0; k < q.rows(); ++k)
    for (int j = 0; j < q.cols(); ++j) m.frames(k, j) = binding.joints[static_cast<size_t>(j)].toFileUnits(q(k, j));
  return m;
}

TimedOutput timePath(const FrameMatrix& path, const std::vector<double>& timestamps_ms, const PlanningBounds& bounds, const RateLimits& rates,
                     const AdaptOptions& options, double limit_fraction, AdaptResult& out) {
  TimedOutput timed;
  if (options.timing == TimingMode::Stretch) {
    RetimeOptions ro = options.retime;
    ro.limit_fraction = limit_fraction;
    TimedPath t = retimeStretch(path, timestamps_ms, rates, ro, &out.retime);
    out.retimed = out.retime.retimed;
    return {std::move(t.q), std::move(t.timestamps_ms), std::move(t.path_s)};
  }
  SmoothOptions so = options.smooth;
  so.limit_fraction = limit_fraction;
  timed.q = smoothKeep(path, timestamps_ms, rates, bounds.lower, bounds.upper, so, &out.smooth);
  timed.t_ms = timestamps_ms;
  timed.path_s.resize(static_cast<size_t>(path.rows()));
  for (int k = 0; k < path.rows(); ++k) timed.path_s[static_cast<size_t>(k)] = k;
  return timed;
}

Unresolved describeUnresolved(const validate::Violation& v, const validate::CheckInput& in, const std::vector<char>& infeasible_path, const std::vector<double>& path_s) {
  Unresolved u;
  u.code = validate::codeName(v.code);
  u.subject = subjectOf(v, in);
  u.frame_first = v.frame_first;
  u.frame_last = v.frame_last;
  const std::string where = v.frame_first == v.frame_last ? fmt::format("frame {}", v.frame_first) : fmt::format("frames {}–{}", v.frame_first, v.frame_last);
  const std::string unit = validate::unitOf(v, *in.trajectory);
  bool reachable = true;
  for (int k = v.frame_first; !infeasible_path.empty() && k <= v.frame_last && k < static_cast<int>(path_s.size()); ++k) {
    const int p = std::clamp(static_cast<int>(std::lround(path_s[static_cast<size_t>(k)])), 0, static_cast<int>(infeasible_path.size()) - 1);
    if (infeasible_path[static_cast<size_t>(p)]) reachable = false;
  }
  if (v.code == validate::ReasonCode::SelfCollision)
    u.message = fmt::format("{}: clearance {:.1f} mm not reached in {} (distance {:.1f} mm){}", u.subject, v.limit, where, v.value,
                            reachable ? "" : " without leaving the joint ranges");
  else
    u.message = fmt::format("{} {}: {:.4g} {} against the limit {:.4g} in {}", u.code, u.subject, v.value, unit, v.limit, where);
  return u;
}

}  // namespace mmmsim::adapt

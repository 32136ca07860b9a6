#include <fmt/format.h>

#include <cmath>

#include "mmmsim/validate/dynamics_track.hpp"
#include "mmmsim/validate/report.hpp"

namespace mmmsim::validate {

std::string formatSummary(const CheckResult& result, const CheckInput& in, const ReportInfo& info, size_t worst) {
  std::string out = fmt::format("{}: {} on {}: {} frames, {} checked states\n", result.pass ? "PASS" : "FAIL",
                                info.motion.empty() ? "trajectory" : info.motion, info.robot.empty() ? "model" : info.robot,
                                result.frames, result.checked_states);
  if (result.dynamics && in.trajectory && in.limits) {
    const DynamicsPeaks p = dynamicsPeaks(*result.dynamics, *in.limits);
    out += "  dynamics: ";
    out += std::isfinite(p.peak_torque_ratio)
               ? fmt::format("peak torque {:.2f} of the limit ({}, frame {})", p.peak_torque_ratio,
                             in.trajectory->joints[static_cast<size_t>(p.peak_torque_joint)].name, p.peak_torque_frame)
               : std::string("no joint has a torque limit");
    if (result.dynamics->legged)
      out += std::isfinite(p.min_cop_inside_m)
                 ? fmt::format("; centre of pressure {} {:.1f} mm {} the support polygon (frame {})", p.min_cop_inside_m >= 0 ? "at least" : "up to",
                               std::abs(p.min_cop_inside_m) * 1e3, p.min_cop_inside_m >= 0 ? "inside" : "outside", p.min_cop_inside_frame)
                 : "; no centre of pressure on a support polygon";
    out += "\n";
  }
  if (result.violations.empty()) return out;
  out += "  violations:";
  for (ReasonCode c : kAllReasonCodes)
    if (result.count(c) > 0) out += fmt::format(" {} {}", codeName(c), result.count(c));
  out += "\n";
  const auto offenders = worstViolations(result, worst);
  out += fmt::format("  worst {}:\n", offenders.size());
  for (const Violation* v : offenders) {
    std::string subject;
    if (v->geom_a >= 0 && in.model) subject = geomName(*in.model, v->geom_a) + " / " + geomName(*in.model, v->geom_b);
    else if (v->site >= 0 && in.model) subject = siteName(*in.model, v->site);
    else if (in.trajectory && v->joint >= 0) subject = jointNameOf(*v, *in.trajectory);
    if (*v->detail && v->code != ReasonCode::CheckError) subject += subject.empty() ? v->detail : std::string(" (") + v->detail + ")";
    const std::string frames = v->frame_first == v->frame_last ? fmt::format("frame {}", v->frame_first)
                                                                : fmt::format("frames {}-{}", v->frame_first, v->frame_last);
    if (v->code == ReasonCode::CheckError) {
      out += fmt::format("    {:<18} {}\n", codeName(v->code), v->message);
      continue;
    }
    const std::string unit = in.trajectory ? unitOf(*v, *in.trajectory) : "";
    std::string extra = v->between_frames ? " (between frames)" : "";
    if (v->code == ReasonCode::NonFinite)
      out += fmt::format("    {:<18} {:<28} {}\n", codeName(v->code), subject, frames);
    else
      out += fmt::format("    {:<18} {:<28} {:<14} value {:.4g} {} vs limit {:.4g} {}{}\n", codeName(v->code), subject, frames,
                         v->value, unit, v->limit, unit, extra);
  }
  return out;
}

}  // namespace mmmsim::validate

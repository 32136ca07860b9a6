#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "mmmsim/validate/report.hpp"
#include "mmmsim/validate/svg.hpp"
#include "report_dynamics.hpp"

namespace mmmsim::validate {
namespace {

using svg::base64;
using svg::escape;

const char* colourOf(ReasonCode c) {
  switch (c) {
    case ReasonCode::JointLimit: return "#d62728";
    case ReasonCode::VelocityLimit: return "#ff7f0e";
    case ReasonCode::AccelerationLimit: return "#bcbd22";
    case ReasonCode::Jump: return "#9467bd";
    case ReasonCode::SelfCollision: return "#e377c2";
    case ReasonCode::NonFinite: return "#000000";
    case ReasonCode::Timestamp: return "#8c564b";
    case ReasonCode::StartState: return "#17becf";
    case ReasonCode::TorqueLimit: return "#7f7f7f";
    case ReasonCode::GroundPenetration: return "#2ca02c";
    case ReasonCode::Floating: return "#1f77b4";
    case ReasonCode::FootSkating: return "#aec7e8";
    case ReasonCode::Balance: return "#ff9896";
    case ReasonCode::CheckError: return "#000000";
  }
  return "#000";
}

const char* kPalette[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};

/// Time in seconds of a frame (its index when timestamps are unusable).
struct TimeAxis {
  std::vector<double> t_s;
  bool from_timestamps = true;
  explicit TimeAxis(const Trajectory& t) {
    const int n = t.frameCount();
    t_s.resize(n);
    bool ok = n > 0;
    for (int k = 0; k < n && ok; ++k) ok = std::isfinite(t.timestamps_ms[k]) && (k == 0 || t.timestamps_ms[k] > t.timestamps_ms[k - 1]);
    from_timestamps = ok;
    for (int k = 0; k < n; ++k) t_s[k] = ok ? (t.timestamps_ms[k] - t.timestamps_ms[0]) * 1e-3 : k;
  }
  double at(double frame) const {
    if (t_s.empty()) return 0;
    const int k = std::clamp(static_cast<int>(std::floor(frame)), 0, static_cast<int>(t_s.size()) - 1);
    const double f = frame - k;
    return k + 1 < static_cast<int>(t_s.size()) ? t_s[k] + f * (t_s[k + 1] - t_s[k]) : t_s[k];
  }
  double end() const { return t_s.empty() ? 1 : std::max(t_s.back(), 1e-3); }
  std::string label() const { return from_timestamps ? "t [s]" : "frame"; }
};

std::string subjectOf(const Violation& v, const CheckInput& in) {
  if (v.geom_a >= 0) return geomName(*in.model, v.geom_a) + " / " + geomName(*in.model, v.geom_b);
  if (v.site >= 0) return siteName(*in.model, v.site);
  if (v.joint >= 0) return jointNameOf(v, *in.trajectory);
  return *v.detail ? v.detail : "";
}

std::string header(const CheckResult& r, const CheckInput& in, const ReportInfo& info) {
  std::string s;
  s += fmt::format(R"(<h1>Pre-flight check: <span class="{}">{}</span></h1>)", r.pass ? "pass" : "fail", r.pass ? "PASS" : "FAIL");
  s += "<table class=\"meta\">";
  s += fmt::format("<tr><th>robot</th><td>{}</td></tr>", escape(info.robot));
  s += fmt::format("<tr><th>motion</th><td>{}{}</td></tr>", escape(info.motion),
                   info.converted_from.empty() ? "" : " (converted from " + escape(info.converted_from) + " on the fly)");
  const Trajectory& t = *in.trajectory;
  const double duration = t.frameCount() > 0 ? t.timestamps_ms.back() - t.timestamps_ms.front() : 0;
  s += fmt::format("<tr><th>frames</th><td>{} ({:.3f} s), {} checked states</td></tr>", r.frames, duration / 1000, r.checked_states);
  const CheckOptions& o = *in.options;
  s += fmt::format(
      "<tr><th>thresholds</th><td>margin {} rad ({} mm for slides), jump {} rad ({} mm for slides), clearance {} mm, collision step {} rad, start tolerance {} rad{}</td></tr>",
      o.limit_margin_rad, o.limit_margin_m * 1000.0, o.jump_rad, o.jump_m * 1000.0, o.clearance_mm, o.collision_step_rad, o.start_tolerance_rad,
      o.start_state ? "" : " (no start state given)");
  if (!info.version.empty()) s += fmt::format("<tr><th>mmmsim</th><td>{}</td></tr>", escape(info.version));
  s += "</table>\n<table class=\"counts\"><tr>";
  for (ReasonCode c : kAllReasonCodes) s += fmt::format("<th>{}</th>", codeName(c));
  s += "</tr><tr>";
  for (ReasonCode c : kAllReasonCodes) s += fmt::format("<td class=\"{}\">{}</td>", r.count(c) ? "bad" : "ok", r.count(c));
  s += "</tr></table>\n";
  return s;
}

/// Frame ranges merged where they overlap or touch, as "a–b, c–d" (at most `shown`, then "+N more").
std::string mergedRanges(std::vector<std::pair<int, int>> ranges, size_t shown, int* frames_covered) {
  std::sort(ranges.begin(), ranges.end());
  std::vector<std::pair<int, int>> merged;
  for (const auto& r : ranges) {
    if (!merged.empty() && r.first <= merged.back().second + 1) merged.back().second = std::max(merged.back().second, r.second);
    else merged.push_back(r);
  }
  std::string s;
  int covered = 0;
  for (size_t i = 0; i < merged.size(); ++i) {
    covered += merged[i].second - merged[i].first + 1;
    if (i == shown) {
      s += fmt::format(" (+{} more)", merged.size() - shown);
      continue;
    }
    if (i > shown) continue;
    if (i) s += ", ";
    s += merged[i].first == merged[i].second ? fmt::format("{}", merged[i].first) : fmt::format("{}–{}", merged[i].first, merged[i].second);
  }
  if (frames_covered) *frames_covered = covered;
  return s;
}

/// One row per (code, joint or geom pair): the findings merged, most frames first. This is what a
/// real capture's thousand violation rows come down to.
std::string groupedFindings(const CheckResult& r, const CheckInput& in) {
  if (r.violations.empty()) return "<h2>Findings</h2>\n<p>No violations.</p>\n";
  struct Group {
    ReasonCode code;
    std::string subject;
    std::vector<std::pair<int, int>> ranges;
    const Violation* worst = nullptr;
    int findings = 0;
  };
  std::map<std::pair<int, std::string>, Group> groups;
  for (const Violation& v : r.violations) {
    Group& g = groups[{static_cast<int>(v.code), subjectOf(v, in)}];
    g.code = v.code;
    g.subject = subjectOf(v, in);
    g.ranges.push_back({v.frame_first, v.frame_last});
    ++g.findings;
    if (!g.worst || v.excess > g.worst->excess) g.worst = &v;
  }
  struct Row {
    int frames;
    std::string html;
  };
  std::vector<Row> rows;
  for (auto& [key, g] : groups) {
    int frames = 0;
    const std::string ranges = mergedRanges(g.ranges, 6, &frames);
    rows.push_back({frames, fmt::format("<tr><td style=\"color:{}\">{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.5g}</td><td>{:.5g}</td><td>{}</td></tr>\n",
                                        colourOf(g.code), codeName(g.code), escape(g.subject), g.findings, ranges, g.worst->value,
                                        g.worst->limit, unitOf(*g.worst, *in.trajectory))});
  }
  std::stable_sort(rows.begin(), rows.end(), [](const Row& a, const Row& b) { return a.frames > b.frames; });
  std::string s = fmt::format("<h2>Findings by code and subject</h2>\n<p class=\"note\">{} violations in {} groups; frame ranges merged, "
                              "groups covering the most frames first; worst = the largest excess over the limit.</p>\n",
                              r.violations.size(), rows.size());
  s += "<table class=\"viol\"><tr><th>code</th><th>joint / geoms</th><th>findings</th><th>frames</th><th>worst</th><th>limit</th><th>unit</th></tr>\n";
  for (const Row& row : rows) s += row.html;
  return s + "</table>\n";
}

std::string violationTable(const CheckResult& r, const CheckInput& in, size_t max_rows) {
  if (r.violations.empty()) return "";
  std::string s = fmt::format("<details><summary>All {} violations, one row each</summary>\n", r.violations.size()) + "<table class=\"viol\"><tr><th>code</th><th>frames</th><th>joint / geoms</th><th>value</th><th>limit</th><th>unit</th><th>note</th></tr>\n";
  size_t rows = 0;
  for (const Violation& v : r.violations) {
    if (rows++ == max_rows) {
      s += fmt::format("<tr><td colspan=\"7\">… {} more (see the JSON report)</td></tr>\n", r.violations.size() - max_rows);
      break;
    }
    std::string note = v.code == ReasonCode::CheckError ? v.message : (v.between_frames ? "between frames only" : v.detail);
    s += fmt::format("<tr><td style=\"color:{}\">{}</td><td>{}–{}</td><td>{}</td><td>{:.5g}</td><td>{:.5g}</td><td>{}</td><td>{}</td></tr>\n",
                     colourOf(v.code), codeName(v.code), v.frame_first, v.frame_last, escape(subjectOf(v, in)), v.value, v.limit,
                     unitOf(v, *in.trajectory), escape(note));
  }
  return s + "</table></details>\n";
}

std::string collisionTimeline(const CheckResult& r, const CheckInput& in, const TimeAxis& time) {
  std::map<std::pair<int, int>, std::vector<const Violation*>> rows;
  for (const Violation& v : r.violations)
    if (v.code == ReasonCode::SelfCollision) rows[{v.geom_a, v.geom_b}].push_back(&v);
  std::string s = "<h2>Collision timeline</h2>\n";
  if (rows.empty()) return s + "<p>No geom pair came closer than the clearance.</p>\n";
  svg::Plot p;
  p.x_min = 0;
  p.x_max = time.end();
  p.left = 260;
  const int row_h = 18;
  p.height = p.top + p.bottom + row_h * static_cast<int>(rows.size());
  p.y_min = 0;
  p.y_max = static_cast<double>(rows.size());
  s += p.begin("self-collisions per geom pair (darker = deeper)", time.label());
  int i = 0;
  for (const auto& [pair, list] : rows) {
    const double y = p.top + i * row_h;
    s += p.label(p.left - 6, y + row_h - 5, geomName(*in.model, pair.first) + " / " + geomName(*in.model, pair.second), "end", 10);
    for (const Violation* v : list) {
      const double depth = std::max(0.0, v->limit - v->value);
      const int shade = static_cast<int>(std::clamp(220 - depth * 6, 40.0, 220.0));
      const std::string colour = v->between_frames ? "#3366cc" : fmt::format("rgb(255,{},{})", shade / 2, shade / 2);
      const double t1 = v->frame_last > v->frame_first ? time.at(v->frame_last) : time.at(v->frame_first) + 0.5 * (time.end() / std::max(1, r.frames));
      s += p.bar(time.at(v->frame_first), t1, y + 3, row_h - 6, colour,
                 fmt::format("frames {}–{}: distance {:.1f} mm (clearance {} mm){}", v->frame_first, v->frame_last, v->value, v->limit,
                             v->between_frames ? ", between frames only" : ""));
    }
    ++i;
  }
  return s + svg::Plot::end() + "<p class=\"note\">Red: at frames; blue: only in sub-sampled states between frames.</p>\n";
}

std::string velocityPlot(const CheckInput& in, const TimeAxis& time) {
  const Trajectory& t = *in.trajectory;
  std::string s = "<h2>Velocity</h2>\n";
  if (t.frameCount() < 2) return s + "<p>Fewer than two frames.</p>\n";
  std::vector<double> x(t.frameCount() - 1);
  for (int k = 1; k < t.frameCount(); ++k) x[k - 1] = 0.5 * (time.t_s[k - 1] + time.t_s[k]);
  std::vector<std::vector<double>> ratio;
  std::vector<int> which;
  double top = 1.2;
  for (int j = 0; j < t.jointCount(); ++j) {
    const double limit = in.limits->joint[j].velocity;
    if (!std::isfinite(limit) || limit <= 0) continue;
    std::vector<double> y(t.frameCount() - 1);
    for (int k = 1; k < t.frameCount(); ++k) {
      const double dt = (t.timestamps_ms[k] - t.timestamps_ms[k - 1]) * 1e-3;
      y[k - 1] = dt > 0 ? std::abs(t.q(k, j) - t.q(k - 1, j)) / dt / limit : NAN;
      if (std::isfinite(y[k - 1])) top = std::max(top, y[k - 1]);
    }
    ratio.push_back(std::move(y));
    which.push_back(j);
  }
  if (ratio.empty()) return s + "<p>No joint has a velocity limit.</p>\n";
  svg::Plot p;
  p.height = 240;
  p.x_max = time.end();
  p.y_max = std::min(top * 1.05, 50.0);
  s += p.begin("|joint velocity| / limit, every joint with a limit (1 = at the limit)", time.label());
  s += p.hline(1.0, "#d62728", false);
  std::vector<std::pair<double, int>> peaks;
  for (size_t i = 0; i < ratio.size(); ++i) {
    s += p.line(x, ratio[i], kPalette[i % 10], 1.0);
    double peak = 0;
    for (double v : ratio[i])
      if (std::isfinite(v)) peak = std::max(peak, v);
    peaks.push_back({peak, static_cast<int>(i)});
  }
  std::sort(peaks.rbegin(), peaks.rend());
  s += svg::Plot::end();
  s += "<p class=\"note\">Highest: ";
  for (size_t i = 0; i < std::min<size_t>(5, peaks.size()); ++i)
    s += fmt::format("<span style=\"color:{}\">{} {:.2f}×</span> ", kPalette[peaks[i].second % 10],
                     escape(t.joints[which[peaks[i].second]].name), peaks[i].first);
  return s + "</p>\n";
}

std::string jointPlots(const CheckResult& r, const CheckInput& in, const TimeAxis& time) {
  const Trajectory& t = *in.trajectory;
  std::string s = "<h2>Joints against their limits</h2>\n<p class=\"note\">Red lines: the joint's range; dashed: range minus the margin; "
                  "shaded: frames with a finding for this joint (colour = reason code).</p>\n";
  for (int j = 0; j < t.jointCount(); ++j) {
    const JointBinding& b = t.joints[j];
    const JointLimit& l = in.limits->joint[j];
    std::vector<double> y(t.frameCount());
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < t.frameCount(); ++k) {
      y[k] = b.toFileUnits(t.q(k, j));
      if (std::isfinite(y[k])) lo = std::min(lo, y[k]), hi = std::max(hi, y[k]);
    }
    const double range_lo = b.toFileUnits(l.lo), range_hi = b.toFileUnits(l.hi);
    if (std::isfinite(range_lo)) lo = std::min(lo, range_lo);
    if (std::isfinite(range_hi)) hi = std::max(hi, range_hi);
    if (!std::isfinite(lo)) lo = -1, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    svg::Plot p;
    p.height = 130;
    p.x_max = time.end();
    p.y_min = lo - 0.04 * (hi - lo);
    p.y_max = hi + 0.04 * (hi - lo);
    std::string body;
    for (const Violation& v : r.violations)
      if (v.joint == j) {
        const double t1 = v.frame_last > v.frame_first ? time.at(v.frame_last) : time.at(v.frame_first) + time.end() / std::max(1, r.frames);
        body += p.band(time.at(v.frame_first), t1, colourOf(v.code), 0.25);
      }
    const double margin = b.toFileUnits(l.margin.value_or(b.translation ? in.options->limit_margin_m : in.options->limit_margin_rad));
    body += p.hline(range_lo, "#d62728", false) + p.hline(range_hi, "#d62728", false);
    body += p.hline(range_lo + margin, "#d62728", true) + p.hline(range_hi - margin, "#d62728", true);
    body += p.line(time.t_s, y, "#1f77b4", 1.3);
    s += p.begin(fmt::format("{} [{}]", b.name, b.translation ? "mm" : "rad"), time.label()) + body + svg::Plot::end();
  }
  return s;
}

}  // namespace

std::string formatReportHtml(const CheckResult& result, const CheckInput& in, const ReportInfo& info,
                             const std::optional<std::string>& worst_frame_png, const std::string& worst_frame_caption) {
  std::string s = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>mmmsim pre-flight check</title>
<style>
body{font-family:sans-serif;margin:1.5em;max-width:1000px;color:#222}
h1 .pass{color:#2ca02c} h1 .fail{color:#d62728}
table{border-collapse:collapse;margin:.6em 0} th,td{border:1px solid #ccc;padding:2px 6px;font-size:13px;text-align:left}
td.bad{background:#fdd;font-weight:bold} td.ok{color:#888}
.note{font-size:12px;color:#555} svg{display:block;margin:4px 0}
img.worst{border:1px solid #999;max-width:100%}
details{margin:1em 0} summary{cursor:pointer;font-weight:bold}
</style></head><body>
)";
  s += header(result, in, info);
  const TimeAxis time(*in.trajectory);
  s += groupedFindings(result, in);
  s += "<h2>Worst frame</h2>\n";
  if (worst_frame_png && !worst_frame_png->empty()) {
    s += fmt::format(R"(<img class="worst" alt="worst frame" src="data:image/png;base64,{}">)", base64(*worst_frame_png));
    s += fmt::format("<p class=\"note\">{}</p>\n", escape(worst_frame_caption));
  } else {
    s += fmt::format("<p class=\"note\">No picture of the worst frame: {}</p>\n",
                     escape(worst_frame_caption.empty() ? std::string("no renderer was available") : worst_frame_caption));
  }
  s += collisionTimeline(result, in, time);
  s += velocityPlot(in, time);
  s += dynamicsSectionHtml(result, in, time.t_s, time.end(), time.label());
  s += jointPlots(result, in, time);
  s += violationTable(result, in, 2000);
  s += "</body></html>\n";
  return s;
}

}  // namespace mmmsim::validate

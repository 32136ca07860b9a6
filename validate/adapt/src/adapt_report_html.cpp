// adapt's self-contained HTML report (see adapt_report.hpp).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mmmsim/validate/adapt/adapt_report.hpp"
#include "mmmsim/validate/report.hpp"
#include "mmmsim/validate/svg.hpp"

namespace mmmsim::adapt {
namespace {

namespace svg = validate::svg;
using svg::escape;

std::vector<double> secondsFromStart(const std::vector<double>& t_ms) {
  std::vector<double> t(t_ms.size());
  for (size_t k = 0; k < t_ms.size(); ++k) t[k] = (t_ms[k] - t_ms.front()) * 1e-3;
  return t;
}

std::string verdictTable(const AdaptResult& r) {
  std::string s = "<table class=\"counts\"><tr><th></th><th>verdict</th>";
  for (validate::ReasonCode c : validate::kAllReasonCodes) s += fmt::format("<th>{}</th>", validate::codeName(c));
  s += "</tr>\n";
  const auto row = [&](const char* name, const validate::CheckResult& c) {
    std::string t = fmt::format("<tr><th>{}</th><td class=\"{}\">{}</td>", name, c.pass ? "okv" : "bad", c.pass ? "PASS" : "FAIL");
    for (validate::ReasonCode code : validate::kAllReasonCodes) t += fmt::format("<td class=\"{}\">{}</td>", c.count(code) ? "bad" : "ok", c.count(code));
    return t + "</tr>\n";
  };
  const std::string input_row = r.converter == "f2" ? std::string("input (f2, as `check --from mmm`)") : "input (" + r.converter + ", as `convert --to` gives it)";
  s += row(input_row.c_str(), r.input_check.result);
  s += row("output (adapted)", r.output_check.result);
  return s + "</table>\n";
}

std::string stageTable(const AdaptResult& r, const AdaptOptions& o) {
  std::string s = "<h2>Stages</h2>\n<table><tr><th>stage</th><th>what it did</th></tr>\n";
  s += fmt::format("<tr><td>1. capture-noise filter</td><td>{}</td></tr>\n",
                   r.filter.applied ? fmt::format("zero-phase Butterworth, {:g} Hz, order {} per pass, at {:g} Hz: {} of {} frames changed", r.filter.cutoff_hz,
                                                  r.filter.order, r.filter.sample_rate_hz, r.filter.frames_changed, r.filter.frames)
                                    : std::string("off"));
  const long solved = std::count(r.path_frame_solved.begin(), r.path_frame_solved.end(), 1);
  if (r.converter != "f2") {
    std::string stance;
    for (size_t f = 0; f < r.robot_retarget.feet.size() && f < r.robot_retarget.stance_frames.size(); ++f)
      stance += fmt::format("{}{} {}", stance.empty() ? "" : ", ", r.robot_retarget.feet[f], r.robot_retarget.stance_frames[f]);
    s += fmt::format("<tr><td>2. {}</td><td>{} frames ({} not converged), {} LM iterations; stance frames pinned: {}</td></tr>\n", r.converter,
                     r.robot_retarget.frames, r.robot_retarget.frames_not_converged, r.robot_retarget.iterations, stance.empty() ? "none" : stance);
  } else
  s += fmt::format("<tr><td>2. constrained retargeting</td><td>{}</td></tr>\n",
                   o.retarget ? fmt::format("{} of {} frames solved (the others are f2's output bit for bit); {} LM iterations in the last round; "
                                            "smallest self-distance {:.1f} mm before, {:.1f} mm after",
                                            solved, r.retarget.frames, r.retarget.iterations, r.retarget.min_distance_in_m * 1000.0,
                                            r.retarget.min_distance_out_m * 1000.0)
                              : std::string("off"));
  if (o.timing == TimingMode::Stretch)
    s += fmt::format("<tr><td>3. timing: stretch</td><td>{}</td></tr>\n",
                     r.retime.retimed ? fmt::format("re-timed under the velocity and acceleration limits{}: ×{:.3f} ({:.2f} s → {:.2f} s, {} frames)",
                                                    adaptSlowdownWords(r),
                                                    r.retime.stretch, r.retime.input_duration_s, r.retime.output_duration_s, r.retime.output_frames)
                                      : std::string("the path already met the limits: timestamps kept, stretch 1"));
  else {
    double worst = 0;
    for (double d : r.smooth.max_deviation) worst = std::max(worst, d);
    s += fmt::format("<tr><td>3. timing: keep</td><td>{}</td></tr>\n",
                     r.smooth.changed ? fmt::format("limit-aware smoother, timestamps kept: largest joint deviation {:.4f} (rad or m)", worst)
                                      : std::string("the path already met the limits: unchanged"));
  }
  s += fmt::format("<tr><td>4. re-check</td><td>{} after {} round(s) (the unchanged checker, same profile and thresholds)</td></tr>\n",
                   r.output_check.result.pass ? "PASS" : "FAIL", r.rounds.size());
  return s + "</table>\n";
}

/// Robots by definition: the path against the MMM motion (what `score --to ROBOT` measures) and
/// where the feet were.
std::string scoreTable(const AdaptResult& r) {
  std::string s = "<h2>Segments against the MMM motion</h2>\n<p class=\"note\">Per frame of the adapted path: the angle between each robot "
                  "body and its aligned MMM segment (the generic retargeting's alignment), against the unfiltered input.</p>\n";
  s += "<table><tr><th>segment</th><th>robot body</th><th>median [°]</th><th>p95 [°]</th><th>max [°]</th></tr>\n";
  for (const SegmentDeviation& d : r.score)
    s += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.2f}</td></tr>\n", d.segment, d.body, d.deg.median, d.deg.p95, d.deg.max);
  s += "</table>\n";
  if (r.feet.empty()) return s;
  s += "<h2>Feet in the output</h2>\n<table><tr><th>foot</th><th>lowest [mm]</th><th>highest [mm]</th><th>stance slip max [mm]</th><th>stance frames</th></tr>\n";
  for (const FootFigures& f : r.feet)
    s += fmt::format("<tr><td>{}</td><td>{:.1f}</td><td>{:.1f}</td><td>{:.1f}</td><td>{}</td></tr>\n", f.foot, f.lowest_mm, f.highest_mm, f.stance_slip_max_mm,
                     f.stance_frames);
  return s + "</table>\n";
}

std::string deviationTable(const AdaptResult& r) {
  if (r.converter != "f2") return scoreTable(r);
  std::string s = "<h2>Deviation from the pure f2 result</h2>\n<p class=\"note\">Per frame of the adapted path against f2 of the unfiltered input "
                  "(filter and retargeting together; for keep also the smoother).</p>\n";
  s += "<table><tr><th>segment</th><th>body</th><th>mean [°]</th><th>p95 [°]</th><th>max [°]</th></tr>\n";
  for (const SegmentDeviation& d : r.segments)
    s += fmt::format("<tr><td>{}</td><td>{}</td><td>{:.2f}</td><td>{:.2f}</td><td>{:.2f}</td></tr>\n", d.segment, d.body, d.deg.mean, d.deg.p95, d.deg.max);
  s += "</table>\n<table><tr><th>hand</th><th>mean [mm]</th><th>p95 [mm]</th><th>max [mm]</th><th>max [% of arm]</th></tr>\n";
  for (const HandDeviation& h : r.hands)
    s += fmt::format("<tr><td>{}</td><td>{:.1f}</td><td>{:.1f}</td><td>{:.1f}</td><td>{:.1f}</td></tr>\n", h.hand, h.mm.mean, h.mm.p95, h.mm.max,
                     100.0 * h.arm_fraction.max);
  return s + "</table>\n";
}

std::string stretchPlot(const AdaptResult& r, const AdaptOptions& o) {
  if (o.timing != TimingMode::Stretch || r.retime.segment_stretch.empty()) return "";
  svg::Plot p;
  p.height = 150;
  p.x_max = o.retime.segment_s * static_cast<double>(r.retime.segment_stretch.size());
  p.y_min = 0;
  p.y_max = std::max(1.2, *std::max_element(r.retime.segment_stretch.begin(), r.retime.segment_stretch.end()) * 1.05);
  std::string s = "<h2>Time stretch per segment of the input</h2>\n" + p.begin(fmt::format("output time / input time per {:g} s of the input", o.retime.segment_s), "input t [s]");
  s += p.hline(1.0, "#888", true);
  for (size_t i = 0; i < r.retime.segment_stretch.size(); ++i) {
    const double v = r.retime.segment_stretch[i];
    const double x0 = o.retime.segment_s * static_cast<double>(i);
    s += p.bar(x0, x0 + 0.9 * o.retime.segment_s, p.py(v), p.py(0) - p.py(v), "#1f77b4", fmt::format("{:.2f} s: ×{:.2f}", x0, v));
  }
  return s + svg::Plot::end();
}

std::string clearancePlot(const AdaptResult& r, const AdaptOptions& o) {
  if (r.clearance_f2_mm.empty() && r.clearance_out_mm.empty()) return "";
  const std::vector<double> t_in = secondsFromStart(r.f2_raw.timestamps_ms), t_out = secondsFromStart(r.output.timestamps_ms);
  const auto clip = [](std::vector<double> v) {
    for (double& x : v) x = std::isfinite(x) ? std::min(x, 100.0) : 100.0;
    return v;
  };
  const std::vector<double> before = clip(r.clearance_f2_mm), after = clip(r.clearance_out_mm);
  double lo = o.check.options.clearance_mm;
  for (double v : before) lo = std::min(lo, v);
  for (double v : after) lo = std::min(lo, v);
  svg::Plot p;
  p.height = 200;
  p.x_max = std::max(t_in.empty() ? 0.0 : t_in.back(), t_out.empty() ? 0.0 : t_out.back());
  p.y_min = lo - 5;
  p.y_max = 100;
  std::string s = "<h2>Clearance timeline</h2>\n" + p.begin("smallest self-distance [mm] (≥ 100 shown as 100)");
  s += p.hline(o.check.options.clearance_mm, "#d62728", false);
  s += p.line(t_in, before, "#999999", 1.2) + p.line(t_out, after, "#1f77b4", 1.4);
  return s + svg::Plot::end() +
         "<p class=\"note\">Grey: f2's output of the input; blue: the adapted output (on its own, stretched, time axis); red: the clearance.</p>\n";
}

std::string jointPlots(const AdaptResult& r) {
  const validate::Trajectory& before = r.input_check.trajectory;
  const validate::Trajectory& after = r.output_check.trajectory;
  const validate::Limits& limits = r.output_check.limits;
  const std::vector<double> t_in = secondsFromStart(before.timestamps_ms), t_out = secondsFromStart(after.timestamps_ms);
  std::string s = "<h2>Joints against their limits, before and after</h2>\n<p class=\"note\">Grey: " + r.converter + "'s output of the input; blue: adapted; "
                  "red: the joint's range, dashed: range minus the margin.</p>\n";
  for (int j = 0; j < after.jointCount() && j < before.jointCount(); ++j) {
    const validate::JointBinding& b = after.joints[static_cast<size_t>(j)];
    const validate::JointLimit& l = limits.joint[static_cast<size_t>(j)];
    std::vector<double> y0(static_cast<size_t>(before.frameCount())), y1(static_cast<size_t>(after.frameCount()));
    double lo = INFINITY, hi = -INFINITY;
    for (int k = 0; k < before.frameCount(); ++k) y0[static_cast<size_t>(k)] = b.toFileUnits(before.q(k, j));
    for (int k = 0; k < after.frameCount(); ++k) y1[static_cast<size_t>(k)] = b.toFileUnits(after.q(k, j));
    for (double v : y0) lo = std::min(lo, v), hi = std::max(hi, v);
    for (double v : y1) lo = std::min(lo, v), hi = std::max(hi, v);
    const double range_lo = b.toFileUnits(l.lo), range_hi = b.toFileUnits(l.hi);
    if (std::isfinite(range_lo)) lo = std::min(lo, range_lo);
    if (std::isfinite(range_hi)) hi = std::max(hi, range_hi);
    if (!std::isfinite(lo) || !std::isfinite(hi)) lo = -1, hi = 1;
    if (hi - lo < 1e-9) lo -= 0.5, hi += 0.5;
    svg::Plot p;
    p.height = 120;
    p.x_max = std::max(t_in.empty() ? 0.0 : t_in.back(), t_out.empty() ? 0.0 : t_out.back());
    p.y_min = lo - 0.04 * (hi - lo);
    p.y_max = hi + 0.04 * (hi - lo);
    const double margin = b.toFileUnits(l.margin.value_or(b.translation ? r.output_check.options.limit_margin_m : r.output_check.options.limit_margin_rad));
    std::string body = p.hline(range_lo, "#d62728", false) + p.hline(range_hi, "#d62728", false);
    body += p.hline(range_lo + margin, "#d62728", true) + p.hline(range_hi - margin, "#d62728", true);
    body += p.line(t_in, y0, "#999999", 1.1) + p.line(t_out, y1, "#1f77b4", 1.3);
    s += p.begin(fmt::format("{} [{}]", b.name, b.translation ? "mm" : "rad")) + body + svg::Plot::end();
  }
  return s;
}

}  // namespace

std::string adaptReportHtml(const AdaptResult& r, const AdaptOptions& o, const AdaptReportInfo& info, const validate::WorstFramePicture& picture) {
  std::string s = R"(<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>mmmsim adapt</title>
<style>
body{font-family:sans-serif;margin:1.5em;max-width:1000px;color:#222}
h1 .pass{color:#2ca02c} h1 .fail{color:#d62728}
table{border-collapse:collapse;margin:.6em 0} th,td{border:1px solid #ccc;padding:2px 6px;font-size:13px;text-align:left}
td.bad{background:#fdd;font-weight:bold} td.ok{color:#888} td.okv{color:#2ca02c;font-weight:bold}
.note{font-size:12px;color:#555} svg{display:block;margin:4px 0}
img.pose{border:1px solid #999;max-width:100%}
</style></head><body>
)";
  s += fmt::format(R"(<h1>adapt: <span class="{}">{}</span></h1>)", r.pass ? "pass" : "fail", r.pass ? "PASS" : "FAIL");
  s += "<table class=\"meta\">";
  s += fmt::format("<tr><th>robot</th><td>{}</td></tr><tr><th>motion</th><td>{}</td></tr>", escape(info.robot), escape(info.motion));
  s += fmt::format("<tr><th>output</th><td>{}</td></tr>",
                   r.pass ? escape(info.output) : std::string("not written: the adapted trajectory does not pass the check"));
  s += fmt::format("<tr><th>options</th><td>filter {}, timing {}, clearance {:g} mm, planning buffer {:g} mm, profile {}</td></tr>",
                   o.filter.cutoff_hz > 0 ? fmt::format("{:g} Hz", o.filter.cutoff_hz) : std::string("off"), timingName(o.timing),
                   o.check.options.clearance_mm, o.retarget_options.buffer_m * 1000.0, info.profile.empty() ? std::string("the robot's default") : escape(info.profile));
  if (!info.version.empty()) s += fmt::format("<tr><th>mmmsim</th><td>{}</td></tr>", escape(info.version));
  s += "</table>\n";
  s += verdictTable(r);
  if (!r.unresolved.empty()) {
    s += "<h2>Could not be satisfied</h2>\n<ul>\n";
    for (size_t i = 0; i < r.unresolved.size() && i < 50; ++i) s += "<li>" + escape(r.unresolved[i].message) + "</li>\n";
    if (r.unresolved.size() > 50) s += fmt::format("<li>… {} more (see the JSON report)</li>\n", r.unresolved.size() - 50);
    s += "</ul>\n";
  }
  s += stageTable(r, o);
  s += deviationTable(r);
  s += r.converter == "f2" ? "<h2>Frame with the largest deviation</h2>\n" : "<h2>The human and the robot</h2>\n";
  if (picture.png && !picture.png->empty())
    s += fmt::format(R"(<img class="pose" alt="f2 and adapted" src="data:image/png;base64,{}">)", svg::base64(*picture.png)) +
         fmt::format("<p class=\"note\">{}</p>\n", escape(picture.caption));
  else
    s += fmt::format("<p class=\"note\">No picture: {}</p>\n", escape(picture.caption));
  s += stretchPlot(r, o);
  s += clearancePlot(r, o);
  s += jointPlots(r);
  s += "<h2>Re-check rounds</h2>\n<table><tr><th>round</th><th>verdict</th><th>findings</th><th>frames solved again</th><th>largest buffer [mm]</th><th>limit fraction</th></tr>\n";
  for (size_t i = 0; i < r.rounds.size(); ++i) {
    const AdaptRound& a = r.rounds[i];
    std::string counts;
    for (validate::ReasonCode c : validate::kAllReasonCodes)
      if (a.count_per_code[static_cast<size_t>(c)]) counts += fmt::format("{} {} ", validate::codeName(c), a.count_per_code[static_cast<size_t>(c)]);
    s += fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{}</td><td>{:.1f}</td><td>{:.3f}</td></tr>\n", i + 1, a.pass ? "PASS" : "FAIL",
                     counts.empty() ? "none" : counts, a.frames_forced, a.max_buffer_m * 1000.0, a.limit_fraction);
  }
  s += "</table>\n</body></html>\n";
  return s;
}

}  // namespace mmmsim::adapt

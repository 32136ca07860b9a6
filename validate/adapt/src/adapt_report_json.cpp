// adapt's JSON report and stdout summary (docs/adapt_report_schema.md).
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mmmsim/validate/adapt/adapt_report.hpp"
#include "mmmsim/validate/report.hpp"

namespace mmmsim::adapt {
namespace {

using json = nlohmann::ordered_json;

json summaryJson(const validate::Summary& s, double scale = 1.0) {
  return {{"mean", s.mean * scale}, {"median", s.median * scale}, {"p95", s.p95 * scale}, {"max", s.max * scale}};
}

json finite(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

bool isGeneric(const AdaptResult& r) { return r.converter != "f2"; }

json countsJson(const validate::CheckResult& r) {
  json counts = json::object();
  for (validate::ReasonCode c : validate::kAllReasonCodes)
    if (r.count(c)) counts[validate::codeName(c)] = r.count(c);
  return counts;
}

json checkJson(const validate::RobotCheck& c) {
  return {{"verdict", c.result.pass ? "pass" : "fail"},
          {"frames", c.result.frames},
          {"violations", c.result.violations.size()},
          {"counts", countsJson(c.result)}};
}

/// Runs of consecutive flagged frames as [first, last] pairs.
json frameRanges(const std::vector<char>& flags) {
  json out = json::array();
  for (size_t k = 0; k < flags.size();) {
    if (!flags[k]) {
      ++k;
      continue;
    }
    size_t e = k;
    while (e + 1 < flags.size() && flags[e + 1]) ++e;
    out.push_back({k, e});
    k = e + 1;
  }
  return out;
}

}  // namespace

std::string timingName(TimingMode mode) { return mode == TimingMode::Stretch ? "stretch" : "keep"; }

std::string adaptSlowdownWords(const AdaptResult& r) {
  std::string s;
  if (r.dynamics_stretch > 1) s += fmt::format(", the path slowed uniformly ×{:.3g} for the dynamics", r.dynamics_stretch);
  if (r.dynamics_acceleration_cap > 0) s += fmt::format(", accelerations capped at {:.3g} × the path's peaks", r.dynamics_acceleration_cap);
  return s;
}

json adaptReportJson(const AdaptResult& r, const AdaptOptions& o, const AdaptReportInfo& info) {
  json j;
  j["report"] = "mmmsim adapt";
  j["schema_version"] = 1;
  j["mmmsim_version"] = info.version;
  j["robot"] = info.robot;
  j["motion"] = info.motion;
  j["converter"] = r.converter;
  j["verdict"] = r.pass ? "pass" : "fail";
  j["output"] = r.pass && !info.output.empty() ? json(info.output) : json(nullptr);
  j["options"] = {{"filter_hz", o.filter.cutoff_hz},
                  {"filter_order", o.filter.order},
                  {"retarget", o.retarget},
                  {"timing", timingName(o.timing)},
                  {"clearance_mm", o.check.options.clearance_mm},
                  {"buffer_mm", o.retarget_options.buffer_m * 1000.0},
                  {"max_rounds", o.max_rounds},
                  {"profile", info.profile.empty() ? json(nullptr) : json(info.profile)}};
  j["input_check"] = checkJson(r.input_check);
  j["output_check"] = checkJson(r.output_check);

  json filter = {{"applied", r.filter.applied}, {"cutoff_hz", r.filter.cutoff_hz}, {"order", r.filter.order},
                 {"sample_rate_hz", r.filter.sample_rate_hz}, {"frames_changed", r.filter.frames_changed}};
  json change = json::object();
  for (const auto& [joint, value] : r.filter.max_change_per_joint) change[joint] = value;
  filter["max_change_per_joint"] = change;
  json retarget = {{"enabled", o.retarget},
                   {"frames", r.retarget.frames},
                   {"frames_solved_last_round", r.retarget.frames_solved},
                   {"frames_solved_any_round", std::count(r.path_frame_solved.begin(), r.path_frame_solved.end(), 1)},
                   {"frames_infeasible", r.retarget.frames_infeasible},
                   {"iterations", r.retarget.iterations},
                   {"min_distance_in_mm", finite(r.retarget.min_distance_in_m * 1000.0)},
                   {"min_distance_out_mm", finite(r.retarget.min_distance_out_m * 1000.0)},
                   {"solved_frames", frameRanges(r.path_frame_solved)}};
  if (isGeneric(r)) {
    const converters::RobotRetargetReport& g = r.robot_retarget;
    json stance = json::object();
    for (size_t f = 0; f < g.feet.size() && f < g.stance_frames.size(); ++f) stance[g.feet[f]] = g.stance_frames[f];
    retarget = {{"enabled", true}, {"converter", r.converter}, {"frames", g.frames}, {"iterations", g.iterations},
                {"frames_not_converged", g.frames_not_converged}, {"stance_frames", stance}, {"seconds", g.seconds}};
  }
  json timing = {{"mode", timingName(o.timing)}};
  if (isGeneric(r)) timing["dynamics_acceleration_cap"] = r.dynamics_acceleration_cap > 0 ? json(r.dynamics_acceleration_cap) : json(nullptr);
  if (isGeneric(r)) timing["dynamics_stretch"] = r.dynamics_stretch;
  if (o.timing == TimingMode::Stretch) {
    timing["retimed"] = r.retime.retimed;
    timing["stretch"] = r.retime.stretch;
    timing["segment_s"] = o.retime.segment_s;
    timing["segment_stretch"] = r.retime.segment_stretch;
    timing["input_duration_s"] = r.retime.input_duration_s;
    timing["output_duration_s"] = r.retime.output_duration_s;
    timing["output_frames"] = r.retime.output_frames;
  } else {
    timing["changed"] = r.smooth.changed;
    timing["iterations"] = r.smooth.iterations;
    timing["converged"] = r.smooth.converged;
    json dev = json::object();
    const LayoutPtr& layout = r.f2_raw.layout;  // the robot's (the output may be missing when timing failed)
    for (size_t i = 0; i < r.smooth.max_deviation.size() && layout && static_cast<int>(i) < layout->dof(); ++i)
      dev[layout->componentName(static_cast<int>(i))] = {{"max", r.smooth.max_deviation[i]}, {"rms", r.smooth.rms_deviation[i]}};
    timing["tracking_loss"] = dev;
  }
  j["stages"] = {{"filter", filter}, {"retarget", retarget}, {"timing", timing}};

  json segments = json::array(), hands = json::array();
  for (const SegmentDeviation& s : r.segments) segments.push_back({{"segment", s.segment}, {"body", s.body}, {"deg", summaryJson(s.deg)}});
  for (const HandDeviation& h : r.hands)
    hands.push_back({{"hand", h.hand}, {"arm_length_mm", h.arm_length_mm}, {"mm", summaryJson(h.mm)}, {"arm_fraction", summaryJson(h.arm_fraction)}});
  if (!isGeneric(r))
    j["deviation"] = {{"from", "f2 of the unfiltered input"},
                      {"segments", segments},
                      {"hands", hands},
                      {"largest", {{"frame", r.frame_largest_deviation}, {"deg", r.largest_deviation_deg}}}};
  json score = json::array();
  for (const SegmentDeviation& s : r.score) score.push_back({{"segment", s.segment}, {"body", s.body}, {"deg", summaryJson(s.deg)}});
  if (isGeneric(r)) j["score"] = {{"against", "the MMM motion (unfiltered), per path frame"}, {"segments", score}};
  json feet = json::array();
  for (const FootFigures& f : r.feet)
    feet.push_back({{"foot", f.foot}, {"lowest_mm", f.lowest_mm}, {"highest_mm", f.highest_mm}, {"stance_slip_max_mm", f.stance_slip_max_mm},
                    {"stance_frames", f.stance_frames}});
  if (!r.feet.empty()) j["feet"] = feet;
  json rounds = json::array();
  for (const AdaptRound& a : r.rounds) {
    json counts = json::object();
    for (validate::ReasonCode c : validate::kAllReasonCodes)
      if (a.count_per_code[static_cast<size_t>(c)]) counts[validate::codeName(c)] = a.count_per_code[static_cast<size_t>(c)];
    rounds.push_back({{"pass", a.pass}, {"counts", counts}, {"frames_forced", a.frames_forced}, {"max_buffer_mm", a.max_buffer_m * 1000.0},
                      {"limit_fraction", a.limit_fraction}, {"dynamics_stretch", a.dynamics_stretch}});
  }
  j["rounds"] = rounds;
  json unresolved = json::array();
  for (const Unresolved& u : r.unresolved)
    unresolved.push_back({{"code", u.code}, {"subject", u.subject}, {"frame_first", u.frame_first}, {"frame_last", u.frame_last}, {"message", u.message}});
  j["unresolved"] = unresolved;
  j["seconds"] = {{"filter", r.seconds_filter}, {"retarget", r.seconds_retarget}, {"timing", r.seconds_timing}, {"check", r.seconds_check}};
  return j;
}

std::string adaptSummary(const AdaptResult& r, const AdaptOptions& o, const AdaptReportInfo& info) {
  std::string s = fmt::format("{} adapt on {}: {} (input as {} gives it: {}, {} violations)\n", r.pass ? "PASS" : "FAIL", info.robot,
                              info.motion, r.converter, r.input_check.result.pass ? "pass" : "fail", r.input_check.result.violations.size());
  s += fmt::format("  filter: {}\n", r.filter.applied ? fmt::format("{:g} Hz, {} of {} frames changed", r.filter.cutoff_hz, r.filter.frames_changed, r.filter.frames)
                                                      : std::string("off"));
  if (isGeneric(r)) {
    std::string stance;
    for (size_t f = 0; f < r.robot_retarget.feet.size() && f < r.robot_retarget.stance_frames.size(); ++f)
      stance += fmt::format("{}{} {}", stance.empty() ? "" : ", ", r.robot_retarget.feet[f], r.robot_retarget.stance_frames[f]);
    s += fmt::format("  retarget (generic): {} frames, {} not converged; stance frames: {}\n", r.robot_retarget.frames,
                     r.robot_retarget.frames_not_converged, stance.empty() ? "none" : stance);
  } else {
    s += fmt::format("  retarget: {} of {} frames solved, {} still infeasible\n",
                     std::count(r.path_frame_solved.begin(), r.path_frame_solved.end(), 1), r.retarget.frames, r.retarget.frames_infeasible);
  }
  if (o.timing == TimingMode::Stretch)
    s += fmt::format("  timing: stretch ×{:.3f} ({:.2f} s → {:.2f} s){}\n", r.retime.stretch, r.retime.input_duration_s, r.retime.output_duration_s,
                     adaptSlowdownWords(r));
  else
    s += fmt::format("  timing: keep ({})\n", r.smooth.changed ? "smoothed" : "unchanged");
  double worst_seg = 0, worst_hand = 0;
  std::string worst_seg_name, worst_hand_name;
  for (const SegmentDeviation& d : r.segments)
    if (d.deg.p95 >= worst_seg) worst_seg = d.deg.p95, worst_seg_name = d.segment;
  for (const HandDeviation& h : r.hands)
    if (h.mm.p95 >= worst_hand) worst_hand = h.mm.p95, worst_hand_name = h.hand;
  if (!isGeneric(r))
    s += fmt::format("  deviation from f2: largest segment p95 {:.2f}° ({}), hand p95 {:.1f} mm ({}); largest {:.2f}° at frame {}\n", worst_seg,
                     worst_seg_name, worst_hand, worst_hand_name, r.largest_deviation_deg, r.frame_largest_deviation);
  if (!r.score.empty()) {
    const auto worst = std::max_element(r.score.begin(), r.score.end(), [](const SegmentDeviation& a, const SegmentDeviation& b) { return a.deg.median < b.deg.median; });
    s += fmt::format("  segments against the MMM: median ≤ {:.1f}° (worst {}), p95 ≤ {:.1f}°\n", worst->deg.median, worst->segment,
                     std::max_element(r.score.begin(), r.score.end(), [](const SegmentDeviation& a, const SegmentDeviation& b) { return a.deg.p95 < b.deg.p95; })->deg.p95);
  }
  for (const FootFigures& f : r.feet)
    s += fmt::format("  foot {}: {:.1f} … {:.1f} mm above the floor, stance slip ≤ {:.1f} mm ({} stance frames)\n", f.foot, f.lowest_mm, f.highest_mm,
                     f.stance_slip_max_mm, f.stance_frames);
  s += fmt::format("  output check: {} after {} round(s)\n", r.output_check.result.pass ? "pass" : "fail", r.rounds.size());
  for (size_t i = 0; i < r.unresolved.size() && i < 10; ++i) s += "  unresolved: " + r.unresolved[i].message + "\n";
  if (r.unresolved.size() > 10) s += fmt::format("  … {} more unresolved (see the report)\n", r.unresolved.size() - 10);
  return s;
}

}  // namespace mmmsim::adapt

#include "report_dynamics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mmmsim/validate/dynamics_track.hpp"
#include "mmmsim/validate/svg.hpp"

namespace mmmsim::validate {
namespace {

std::string dot(const svg::Plot& p, double x_mm, double y_mm, const std::string& colour, const std::string& tooltip) {
  return fmt::format(R"(<circle cx="{:.1f}" cy="{:.1f}" r="5" fill="{}"><title>{}</title></circle>)", p.px(x_mm), p.py(y_mm), colour,
                     svg::escape(tooltip));
}

/// The BALANCE finding with the largest excess (nullptr when none).
const Violation* worstBalance(const CheckResult& r) {
  const Violation* worst = nullptr;
  for (const Violation& v : r.violations)
    if (v.code == ReasonCode::Balance && (!worst || v.excess > worst->excess)) worst = &v;
  return worst;
}

}  // namespace

std::string supportPolygonSvg(const DynamicsTrack& d, int k, const std::string& title) {
  const std::vector<Eigen::Vector2d>& polygon = d.support_polygon_m[static_cast<size_t>(k)];
  std::vector<Eigen::Vector2d> shown = polygon;
  const Eigen::Vector2d com = d.p_floor_com_m.row(k).head<2>().transpose(), cop = d.p_floor_cop_m.row(k).transpose();
  shown.push_back(com);
  if (cop.allFinite()) shown.push_back(cop);
  Eigen::Vector2d lo = shown[0], hi = shown[0];
  for (const Eigen::Vector2d& q : shown) lo = lo.cwiseMin(q), hi = hi.cwiseMax(q);
  lo -= Eigen::Vector2d::Constant(0.05), hi += Eigen::Vector2d::Constant(0.05);
  // Equal scale on both axes: x forward to the right, y left upwards (floor frame, top view).
  svg::Plot p;
  p.x_min = lo.x() * 1e3, p.x_max = hi.x() * 1e3, p.y_min = lo.y() * 1e3, p.y_max = hi.y() * 1e3;
  const double px_per_mm = std::min(520.0 / (p.x_max - p.x_min), 420.0 / (p.y_max - p.y_min));
  p.width = p.left + p.right + static_cast<int>(std::lround((p.x_max - p.x_min) * px_per_mm));
  p.height = p.top + p.bottom + static_cast<int>(std::lround((p.y_max - p.y_min) * px_per_mm));
  std::string s = p.begin(title, "floor x [mm] (y up)");
  if (!polygon.empty()) {
    std::string points;
    for (const Eigen::Vector2d& q : polygon) points += fmt::format("{:.1f},{:.1f} ", p.px(q.x() * 1e3), p.py(q.y() * 1e3));
    s += fmt::format(R"(<polygon points="{}" fill="#2ca02c" fill-opacity="0.2" stroke="#2ca02c"><title>support polygon: hull of the stance feet's contact points</title></polygon>)",
                     points);
  }
  s += dot(p, com.x() * 1e3, com.y() * 1e3, "#1f77b4", fmt::format("centre of mass ({:.1f}, {:.1f}) mm", com.x() * 1e3, com.y() * 1e3));
  if (cop.allFinite())
    s += dot(p, cop.x() * 1e3, cop.y() * 1e3, "#d62728", fmt::format("centre of pressure ({:.1f}, {:.1f}) mm", cop.x() * 1e3, cop.y() * 1e3));
  return s + svg::Plot::end();
}

std::string dynamicsSectionHtml(const CheckResult& r, const CheckInput& in, const std::vector<double>& t_s, double t_end,
                                const std::string& time_label) {
  if (!r.dynamics) return "";
  const DynamicsTrack& d = *r.dynamics;
  const DynamicsPeaks peaks = dynamicsPeaks(d, *in.limits);
  std::string s = "<h2>Dynamics</h2>\n<p class=\"note\">Inverse dynamics (mj_inverse) on the frames' positions with velocities and "
                  "accelerations from the three-point stencil on the time grid";
  s += d.legged ? "; the contact wrench spread over the stance feet within friction cones (validate/README.md).</p>\n" : ".</p>\n";
  std::vector<double> ratio(t_s.size());
  double top = 1.2;
  for (size_t k = 0; k < t_s.size(); ++k) {
    ratio[k] = d.peak_torque_ratio[static_cast<int>(k)];
    if (std::isfinite(ratio[k])) top = std::max(top, ratio[k]);
  }
  if (std::isfinite(peaks.peak_torque_ratio)) {
    svg::Plot p;
    p.height = 200;
    p.x_max = t_end;
    p.y_max = std::min(top * 1.05, 20.0);
    s += p.begin("largest |torque| / limit over the joints, per frame (1 = at the limit)", time_label) + p.hline(1.0, "#d62728", false) +
         p.line(t_s, ratio, "#7f7f7f", 1.2) + svg::Plot::end();
    s += fmt::format("<p class=\"note\">Peak {:.2f}× the limit: {} at frame {}.</p>\n", peaks.peak_torque_ratio,
                     svg::escape(in.trajectory->joints[static_cast<size_t>(peaks.peak_torque_joint)].name), peaks.peak_torque_frame);
  } else {
    s += "<p>No joint has a torque limit (TORQUE_LIMIT has nothing to compare against).</p>\n";
  }
  if (!d.legged) return s;
  const models::DynamicsThresholds& th = in.options->dynamics_thresholds ? *in.options->dynamics_thresholds : in.ground->dynamics;
  std::vector<double> margin(t_s.size());
  double lo = -th.cop_margin_mm, hi = 2 * th.cop_margin_mm;
  for (size_t k = 0; k < t_s.size(); ++k) {
    margin[k] = d.cop_inside_m[static_cast<int>(k)] * 1e3;
    if (std::isfinite(margin[k])) lo = std::min(lo, margin[k]), hi = std::max(hi, margin[k]);
  }
  svg::Plot p;
  p.height = 200;
  p.x_max = t_end;
  p.y_min = std::max(lo, -500.0) - 5, p.y_max = hi + 5;
  s += p.begin("centre of pressure inside the support polygon [mm] (dashed: the margin; gaps: no support or no push)", time_label) +
       p.hline(0.0, "#d62728", false) + p.hline(th.cop_margin_mm, "#d62728", true) + p.line(t_s, margin, "#2ca02c", 1.2) + svg::Plot::end();
  if (const Violation* v = worstBalance(r)) {
    const int k = std::clamp(v->frame_worst, 0, static_cast<int>(t_s.size()) - 1);
    s += supportPolygonSvg(d, k, fmt::format("worst BALANCE ({}), frame {}: top view", v->detail, k));
    s += "<p class=\"note\">Green: the support polygon (hull of the stance feet's contact points); red: the centre of pressure; "
         "blue: the centre of mass; floor frame, x to the right, y up, mm.</p>\n";
  }
  return s;
}

}  // namespace mmmsim::validate

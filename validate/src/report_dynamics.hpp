#pragma once
// The HTML report's dynamics section (check --dynamics): peak torque ratio and centre-of-pressure
// margin over time, and for the worst BALANCE finding a top view of that frame's support polygon
// with the centre of pressure and of mass. Internal to the reports (report_html.cpp).
#include <string>
#include <vector>

#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {

/// Empty when the result has no dynamics pass. `t_s`: each frame's time on the report's axis.
std::string dynamicsSectionHtml(const CheckResult& result, const CheckInput& input, const std::vector<double>& t_s, double t_end,
                                const std::string& time_label);

/// The top view (SVG) of frame `frame`'s support polygon, centre of pressure and centre of mass.
std::string supportPolygonSvg(const DynamicsTrack& track, int frame, const std::string& title);

}  // namespace mmmsim::validate

#pragma once
// adapt's reports: a text summary for stdout, the JSON report (schema: docs/adapt_report_schema.md)
// and a self-contained HTML page (verdicts of input and output side by side, what each stage
// changed, deviation and stretch figures, joints against limits before/after, the clearance
// timeline, and the frame with the largest deviation as a picture the caller rendered).
#include <nlohmann/json.hpp>
#include <string>

#include "mmmsim/validate/adapt/adapt.hpp"
#include "mmmsim/validate/worst_frame.hpp"

namespace mmmsim::adapt {

struct AdaptReportInfo {
  std::string robot;    ///< "armar3"
  std::string motion;   ///< input file as given
  std::string output;   ///< TRAJ as given (written only when the result passed)
  std::string profile;  ///< profile file, or "" for the robot's default
  std::string version;  ///< mmmsim version
};

std::string timingName(TimingMode mode);

nlohmann::ordered_json adaptReportJson(const AdaptResult& result, const AdaptOptions& options, const AdaptReportInfo& info);

/// A few lines: verdicts, what each stage did, stretch, the largest deviations; on a fail what
/// could not be satisfied where.
std::string adaptSummary(const AdaptResult& result, const AdaptOptions& options, const AdaptReportInfo& info);

/// ", the path slowed uniformly ×4 for the dynamics, accelerations capped at …": what the re-check
/// rounds did to the timing (empty when nothing), for the summary and the HTML report.
std::string adaptSlowdownWords(const AdaptResult& result);

/// `picture`: f2 and adapted at frame_largest_deviation side by side (or why there is none).
std::string adaptReportHtml(const AdaptResult& result, const AdaptOptions& options, const AdaptReportInfo& info,
                            const validate::WorstFramePicture& picture);

}  // namespace mmmsim::adapt

#pragma once
// The three outputs of a check (SPEC §6): a short text summary for stdout, the JSON report
// (schema: docs/report_schema.md) and a self-contained HTML page. All are pure functions of the
// result and its input; writing them to files (atomically) is the caller's job.
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {

/// Where the trajectory came from, for the report's header.
struct ReportInfo {
  std::string robot;          ///< e.g. "armar3", or the MJCF model's name
  std::string motion;         ///< input file as given
  std::string converted_from; ///< source layout when converted on the fly ("mmm"), else empty
  std::string version;        ///< mmmsim version
};

/// "rad", "mm", "rad/s", "mm/s", "rad/s^2", "mm/s^2", "ms", "N·m", "N" or "" for a violation.
std::string unitOf(const Violation& v, const Trajectory& trajectory);
/// The joint name or "geomA", "geomB" names of a violation's subject ("" when it has none).
std::string jointNameOf(const Violation& v, const Trajectory& trajectory);

/// The JSON report; `verdict`, `frames`, `checked_states`, `violations`, `summary`, ….
nlohmann::ordered_json reportJson(const CheckResult& result, const CheckInput& input, const ReportInfo& info);

/// "PASS"/"FAIL" line, counts per code, the `worst` worst offenders, one per line.
std::string formatSummary(const CheckResult& result, const CheckInput& input, const ReportInfo& info, size_t worst = 5);

/// The HTML page: verdict and counts, violation table, collision timeline, velocity plot, one
/// position plot per joint against its limits, and the worst frame as an embedded PNG when
/// `worst_frame_png` holds PNG bytes (otherwise a note says no picture was rendered).
std::string formatReportHtml(const CheckResult& result, const CheckInput& input, const ReportInfo& info,
                             const std::optional<std::string>& worst_frame_png = std::nullopt,
                             const std::string& worst_frame_caption = {});

}  // namespace mmmsim::validate

// The JSON report of a marker fit (schema in README.md).
#include <nlohmann/json.hpp>

#include "mmmsim/converters/markerfit/fit.hpp"

namespace mmmsim::markerfit {
namespace {
nlohmann::ordered_json statsJson(const Stats& s) {
  return {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}};
}
}  // namespace

std::string fitReportJson(const FitResult& r, const std::string& c3d_file, const std::string& marker_set) {
  nlohmann::ordered_json j;
  j["file"] = c3d_file;
  j["marker_set"] = marker_set;
  j["height_m"] = r.height_m;
  j["height_estimated"] = r.height_estimated;
  j["height_estimate_m"] = r.height_estimate_m;
  j["height_searched"] = r.height_searched;
  j["calibrated"] = r.calibrated;
  j["solver"] = solverName(r.solver);
  j["units"] = "mm";
  j["frames_fitted"] = r.frames.size();
  int frames_missing = 0, over_rms = 0, over_max = 0;
  for (const FrameFit& f : r.frames) {
    if (f.visible < static_cast<int>(r.markers.size())) ++frames_missing;
    if (f.rms_mm >= 20.0) ++over_rms;
    if (f.max_mm >= 40.0) ++over_max;
  }
  j["summary"] = {{"rms_mm", statsJson(r.rms_mm)},
                  {"max_mm", statsJson(r.max_mm)},
                  {"frames_with_missing_markers", frames_missing},
                  {"frames_rms_over_20mm", over_rms},
                  {"frames_max_over_40mm", over_max},
                  {"fit_seconds", r.fit_seconds},
                  {"fit_cpu_seconds", r.fit_cpu_seconds},
                  {"calibration_seconds", r.calibration_seconds},
                  {"calibration_cpu_seconds", r.calibration_cpu_seconds},
                  {"setup_seconds", r.setup_seconds},
                  {"frames_per_second", r.fit_seconds > 0 ? static_cast<double>(r.frames.size()) / r.fit_seconds : 0.0},
                  {"frames_per_cpu_second", r.fit_cpu_seconds > 0 ? static_cast<double>(r.frames.size()) / r.fit_cpu_seconds : 0.0}};
  j["unmapped_labels"] = r.unmapped_labels;
  nlohmann::ordered_json markers = nlohmann::ordered_json::array();
  for (const MarkerSummary& m : r.markers)
    markers.push_back({{"label", m.label},
                       {"site", m.site},
                       {"mean_error_mm", m.mean_error_mm},
                       {"seen_frames", m.seen_frames},
                       {"calibration_offset_mm", {m.calibration_offset_mm.x(), m.calibration_offset_mm.y(), m.calibration_offset_mm.z()}}});
  j["markers"] = markers;
  nlohmann::ordered_json frames = nlohmann::ordered_json::array();
  for (const FrameFit& f : r.frames) {
    nlohmann::ordered_json worst = nlohmann::ordered_json::array();
    for (const MarkerError& e : f.worst) worst.push_back({{"label", e.label}, {"error_mm", e.error_mm}});
    frames.push_back({{"frame", f.frame_number},
                      {"time_ms", f.time_ms},
                      {"visible", f.visible},
                      {"rms_mm", f.rms_mm},
                      {"max_mm", f.max_mm},
                      {"iterations", f.iterations},
                      {"converged", f.converged},
                      {"worst", worst}});
  }
  j["frames"] = frames;
  return j.dump(1) + "\n";
}

}  // namespace mmmsim::markerfit

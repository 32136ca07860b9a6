// mmmsim fit FILE.c3d --markerset NAME|PATH [--height H] --out motion.txt [--report fit.json]
// [--frames A:B] [--solver lm|ceres] [--no-calibrate] [--no-height-search] [--quiet]: fits the MMM model to the markers
// of a C3D file; the motion (seed text format, MMM layout) and the report are written atomically
// after the whole fit succeeded.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <iostream>
#include <optional>

#include "command.hpp"
#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/core/progress_bar.hpp"

namespace mmmsim::cli {
namespace {
/// "A:B" (C3D frame numbers, inclusive; either side may be empty).
std::pair<long, long> parseFrames(const std::string& text) {
  const auto colon = text.find(':');
  if (colon == std::string::npos) throw UsageError("--frames expects A:B (C3D frame numbers), got '" + text + "'");
  auto num = [&](const std::string& s) -> long {
    if (s.empty()) return -1;
    std::size_t used = 0;
    long v = 0;
    try {
      v = std::stol(s, &used);
    } catch (const std::exception&) {
      used = 0;
    }
    if (used != s.size() || v < 0) throw UsageError("--frames expects A:B with non-negative integers, got '" + text + "'");
    return v;
  };
  return {num(text.substr(0, colon)), num(text.substr(colon + 1))};
}
}  // namespace

void registerFit(CLI::App& app) {
  struct Options {
    std::string file, markerset, out, report, frames, solver = "lm";
    double height_m = 0.0;
    bool no_calibrate = false, no_height_search = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("fit", "Fit the MMM model to the markers of a C3D file (markers -> MMM motion)");
  sub->add_option("FILE", opt->file, "C3D file")->required();
  sub->add_option("--markerset", opt->markerset, "built-in marker set (cmu, kit) or a mapping file")->required();
  sub->add_option("--height", opt->height_m, "body height in metres, 0.5..2.5 (default or 0: estimated from the markers)");
  sub->add_option("--out", opt->out, "MMM motion in the seed text format")->required();
  sub->add_option("--report", opt->report, "JSON report: per-frame marker RMS/max error, worst markers, summary");
  sub->add_option("--frames", opt->frames, "C3D frame numbers A:B (inclusive) to fit");
  sub->add_option("--solver", opt->solver, "per-frame solver: lm (bounded Levenberg-Marquardt, default) or ceres")
      ->capture_default_str();
  sub->add_flag("--no-calibrate", opt->no_calibrate, "skip the per-capture marker-offset calibration");
  sub->add_flag("--no-height-search", opt->no_height_search,
                "use the marker-distance height estimate as it is (default: best of estimate x 0.85..1.05 by a short calibration)");
  sub->add_flag("--quiet", opt->quiet, "no progress on stderr (shown for >= 200 frames: a bar on a terminal, a line per 10 % otherwise)");
  addCommand(app, sub, [opt] {
    if (!std::isfinite(opt->height_m) || opt->height_m < 0 || (opt->height_m > 0 && (opt->height_m < 0.5 || opt->height_m > 2.5)))
      throw UsageError(fmt::format("--height {} m is outside 0.5..2.5 m (0: estimate from the markers)", opt->height_m));
    ensureNotAnInput(opt->out, {opt->file});
    if (!opt->report.empty()) ensureNotAnInput(opt->report, {opt->file, opt->out});
    const markerfit::MarkerSet set = markerfit::loadMarkerSet(opt->markerset);
    const c3d::Capture capture = c3d::readC3d(opt->file);
    for (const std::string& w : capture.warnings) std::cerr << "mmmsim: warning: " << opt->file << ": " << w << "\n";
    markerfit::FitOptions fo;
    fo.height_m = opt->height_m;
    fo.calibrate = !opt->no_calibrate;
    fo.search_height = !opt->no_height_search;
    fo.solver = markerfit::parseSolver(opt->solver);
    if (!opt->frames.empty()) std::tie(fo.first_frame, fo.last_frame) = parseFrames(opt->frames);
    // Progress on stderr for fits of >= 200 frames unless --quiet: a bar redrawn in place on a
    // terminal, one line per 10 % otherwise (logs, pipes).
    std::optional<ProgressBar> progress;
    if (!opt->quiet)
      fo.progress = [&progress](long done, long total) {
        if (!progress) progress.emplace("fit", total, total >= 200 ? ProgressBar::Mode::Auto : ProgressBar::Mode::Never, stderr, 10);
        progress->update(done);
      };
    const markerfit::FitResult r = markerfit::fitCapture(capture, set, fo);
    if (progress) progress->finish();
    writeMotionText(opt->out, r.motion);
    if (!opt->report.empty()) writeFileAtomically(opt->report, markerfit::fitReportJson(r, opt->file, set.name));
    if (!r.unmapped_labels.empty()) {
      std::string l;
      for (const auto& s : r.unmapped_labels) l += " " + s;
      std::cerr << "warning: marker-set labels not in the file (not fitted):" << l << "\n";
    }
    std::cout << fmt::format(
        "{}: {} frames fitted with marker set '{}' ({} markers), height {:.3f} m ({}), calibration {}\n"
        "marker RMS per frame [mm]: mean {:.1f}, median {:.1f}, p95 {:.1f}, max {:.1f}; max error per frame [mm]: median {:.1f}, p95 {:.1f}\n"
        "fit {:.2f} s ({:.0f} frames/s), calibration {:.2f} s; wrote {}\n",
        opt->file, r.frames.size(), set.name, r.markers.size(), r.height_m,
        r.height_searched    ? fmt::format("searched around the estimate {:.3f} m", r.height_estimate_m)
        : r.height_estimated ? std::string("estimated")
                             : std::string("given"),
        r.calibrated ? "on" : "off", r.rms_mm.mean, r.rms_mm.median, r.rms_mm.p95, r.rms_mm.max, r.max_mm.median, r.max_mm.p95,
        r.fit_seconds, r.fit_seconds > 0 ? static_cast<double>(r.frames.size()) / r.fit_seconds : 0.0, r.calibration_seconds, opt->out);
    return 0;
  });
}

}  // namespace mmmsim::cli

// mmmsim render-suite --count N --seed S --out DIR [--captures DIR …] [--scenes DIR …] [--real-share F]
// Draws a tracker evaluation suite (scenarios/stereo_suite.hpp): OUT/scenes/<name>.json, one stereo
// scenario per scene (render each with `mmmsim render`), and OUT/suite.json listing them with
// their motion sources. scripts/eval_tracker_suite.sh renders, tracks and scores a suite.
#include <fmt/format.h>

#include <algorithm>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/scenarios/stereo_suite.hpp"

namespace mmmsim::cli {
namespace {
namespace fs = std::filesystem;

/// The motion files of `dir` (recursively: *.xml, *.bvh, *.txt) that read as MMM motions; files
/// that do not (e.g. the MMM model's own XML next to the captures) are skipped with a note.
std::vector<scenarios::SuiteCapture> capturesIn(const fs::path& dir, bool quiet) {
  if (!fs::is_directory(dir)) throw UsageError("--captures: '" + dir.string() + "' is not a directory");
  std::vector<fs::path> files;
  for (const auto& e : fs::recursive_directory_iterator(dir)) {
    const std::string ext = e.path().extension().string();
    if (e.is_regular_file() && (ext == ".xml" || ext == ".bvh" || ext == ".txt")) files.push_back(fs::weakly_canonical(fs::absolute(e.path())));
  }
  std::sort(files.begin(), files.end());
  std::vector<scenarios::SuiteCapture> captures;
  for (const fs::path& f : files) {
    try {
      const Motion m = converters::readMotionAnyDetailed(f, converters::MotionFormat::Auto).motion;
      if (m.layout->name() != "mmm" || m.frameCount() < 2) continue;
      const int t = m.layout->at("tRT").offset;
      const double mx = m.frames.col(t).mean(), my = m.frames.col(t + 1).mean();
      double extent_mm = 0;
      for (int i = 0; i < m.frameCount(); ++i) extent_mm = std::max(extent_mm, std::hypot(m.frames(i, t) - mx, m.frames(i, t + 1) - my));
      captures.push_back({f, f.stem().string(), m.durationMs() / 1000, extent_mm / 1000});
    } catch (const InputError& e) {
      if (!quiet) std::cerr << "mmmsim render-suite: skipped " << f.string() << " (not a motion: " << e.what() << ")\n";
    }
  }
  return captures;
}

}  // namespace

void registerRenderSuite(CLI::App& app) {
  struct Options {
    int count = 40;
    std::uint64_t seed = 1;
    std::string out;
    std::vector<std::string> captures, scenes;
    double real_share = 0.5;
    bool quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("render-suite",
                                     "Draw a generated stereo evaluation suite (scene files for `mmmsim render`; "
                                     "scripts/eval_tracker_suite.sh renders, tracks and scores it)");
  sub->add_option("--count", opt->count, "number of scenes")->capture_default_str()->check(CLI::Range(1, 100000));
  sub->add_option("--seed", opt->seed, "suite seed (same seed → the same scenes)")->capture_default_str();
  sub->add_option("--out", opt->out, "output directory: scenes/<name>.json and suite.json")->required();
  sub->add_option("--captures", opt->captures, "folder(s) of real captures (KIT XML, BVH, MMM text) to cut clips from");
  sub->add_option("--scenes", opt->scenes, "folder(s) of keyframe stereo scenes whose motions to reuse");
  sub->add_option("--real-share", opt->real_share, "share of scenes with captured motion")->capture_default_str()->check(CLI::Range(0.0, 1.0));
  sub->add_flag("--quiet", opt->quiet, "no summary");
  addCommand(app, sub, [opt] {
    scenarios::SuiteOptions options;
    options.count = opt->count;
    options.seed = opt->seed;
    options.real_share = opt->real_share;
    for (const std::string& d : opt->captures)
      for (auto& c : capturesIn(d, opt->quiet)) options.captures.push_back(std::move(c));
    for (const std::string& d : opt->scenes) {
      if (!fs::is_directory(d)) throw UsageError("--scenes: '" + d + "' is not a directory");
      for (auto& k : scenarios::keyframeScenesIn(d)) options.keyframe_scenes.push_back(std::move(k));
    }
    if (options.captures.empty() && options.keyframe_scenes.empty())
      throw UsageError("nothing to draw motion from: give --captures and/or --scenes with motions in them");
    const std::vector<scenarios::SuiteScene> scenes = scenarios::drawStereoSuite(options);

    nlohmann::ordered_json index;
    index["suite_seed"] = opt->seed;
    index["count"] = opt->count;
    index["real_share"] = opt->real_share;
    index["captures"] = nlohmann::ordered_json::array();
    for (const auto& c : options.captures)
      index["captures"].push_back({{"file", c.file.string()}, {"duration_s", c.duration_s}, {"path_extent_m", c.path_extent_m}});
    index["scenes"] = nlohmann::ordered_json::array();
    std::vector<std::pair<fs::path, std::string>> files;
    for (const auto& s : scenes) {
      const fs::path file = fs::path(opt->out) / "scenes" / (s.name + ".json");
      files.emplace_back(file, s.scenario.dump(2) + "\n");
      index["scenes"].push_back({{"name", s.name}, {"file", fs::path("scenes") / (s.name + ".json")}, {"motion_source", s.motion_source}});
    }
    files.emplace_back(fs::path(opt->out) / "suite.json", index.dump(2) + "\n");
    fs::create_directories(fs::path(opt->out) / "scenes");
    writeFilesAtomically(files);
    if (!opt->quiet) {
      const auto real = std::count_if(scenes.begin(), scenes.end(), [](const auto& s) { return s.motion_source.rfind("capture:", 0) == 0; });
      std::cerr << fmt::format("mmmsim render-suite: {} scenes ({} with captured motion from {} captures, {} from {} keyframe scenes) → {}\n",
                               scenes.size(), real, options.captures.size(), scenes.size() - static_cast<size_t>(real),
                               options.keyframe_scenes.size(), opt->out);
    }
    return 0;
  });
}

}  // namespace mmmsim::cli

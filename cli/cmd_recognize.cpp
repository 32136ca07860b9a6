// mmmsim recognize MOTION [--model M] [--json] [--online]     the class of a motion (or its intervals)
// mmmsim recognize train [DIR [--labels L]] [--library SEED] --out MODEL.json [--method dtw|dba] [--joints …] [--weight P=W] …
//                        (DIR: labelled motions; --library: the generated action library, in memory; or both)
// mmmsim recognize generate --out DIR [--seed S] [--per-class N] [--actions DIR …]
// mmmsim recognize eval DIR [--labels L] [--model M] [--json R] [--png P] [--html H]
// Action recognition from the MMM through its converter module (recognition/). Without --model
// the default model built with mmmsim (recognition_default_model.json beside the executable).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>
#include <sstream>

#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/recognition/evaluation.hpp"
#include "mmmsim/recognition/labelled_set.hpp"
#include "mmmsim/recognition/recognizer.hpp"
#include "mmmsim/scenarios/action_library.hpp"
#include "mmmsim/validate/svg.hpp"

namespace mmmsim::cli {
namespace {

namespace fs = std::filesystem;
namespace rec = recognition;

constexpr const char* kDefaultModelName = "recognition_default_model.json";

fs::path defaultModelPath() {
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) throw UsageError("recognize: cannot locate the executable to find the default model; give --model");
  return exe.parent_path() / kDefaultModelName;
}

rec::Model loadModel(const std::string& path) {
  const fs::path p = path.empty() ? defaultModelPath() : fs::path(path);
  if (path.empty() && !fs::exists(p)) throw UsageError("recognize: the default model " + p.string() + " is missing (rebuild mmmsim, or give --model)");
  return rec::readModel(p);
}

std::vector<scenarios::Action> actionsFrom(const std::vector<std::string>& dirs) {
  std::vector<fs::path> paths(dirs.begin(), dirs.end());
  if (paths.empty()) paths = {"scenarios/data", "scenarios/actions"};
  std::vector<scenarios::Action> actions = scenarios::loadActions(paths);
  if (actions.empty()) throw InputError("recognize: no action files in the given directories");
  return actions;
}

std::string html(const rec::Evaluation& e, const std::string& title, const std::vector<unsigned char>& png) {
  using validate::svg::escape;
  std::ostringstream s;
  s << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << escape(title) << "</title>"
    << "<style>body{font-family:sans-serif;margin:2em}table{border-collapse:collapse}td,th{border:1px solid #ccc;padding:3px 6px;"
       "text-align:right}td.d{background:#d9f2d9}td.o{background:#f6d5d5}</style></head><body>\n";
  s << "<h1>" << escape(title) << "</h1>\n";
  s << fmt::format("<p>{} of {} motions recognised correctly: <b>{:.1f} %</b>.</p>\n", e.correct(), e.motions.size(), 100 * e.accuracy());
  std::string bytes(png.begin(), png.end());
  s << "<img alt=\"confusion matrix\" src=\"data:image/png;base64," << validate::svg::base64(bytes) << "\">\n";
  s << "<h2>Confusion matrix (rows: truth, columns: recognised)</h2>\n<table><tr><th></th>";
  for (const std::string& c : e.classes) s << "<th>" << escape(c) << "</th>";
  s << "</tr>\n";
  for (size_t r = 0; r < e.classes.size(); ++r) {
    s << "<tr><th>" << escape(e.classes[r]) << "</th>";
    for (size_t c = 0; c < e.classes.size(); ++c) {
      const int n = e.confusion[r][c];
      s << "<td" << (n ? (r == c ? " class=\"d\"" : " class=\"o\"") : "") << ">" << (n ? std::to_string(n) : "") << "</td>";
    }
    s << "</tr>\n";
  }
  s << "</table>\n<h2>Misrecognised</h2>\n<table><tr><th>motion</th><th>truth</th><th>recognised</th><th>score</th><th>runner-up</th>"
       "<th>score</th></tr>\n";
  for (const rec::EvaluatedMotion& m : e.motions)
    if (m.truth != m.result.label)
      s << fmt::format("<tr><td>{}</td><td>{}</td><td>{}</td><td>{:.4f}</td><td>{}</td><td>{:.4f}</td></tr>\n", escape(m.source),
                       escape(m.truth), escape(m.result.label), m.result.score, escape(m.result.runner_up), m.result.runner_up_score);
  s << "</table>\n</body></html>\n";
  return s.str();
}

}  // namespace

void registerRecognize(CLI::App& app) {
  struct Options {
    // recognize
    std::string motion, model, layout = "mmm";
    bool json = false, online = false;
    double step_s = 0.25;
    // train
    std::string dir, labels, out, method = "dtw", joints = "arms,trunk,head";
    std::vector<std::string> weights, actions;
    double rate_hz = 20, band = 0.15;
    int length = 40, per_class = 30;
    bool no_mirror = false;
    std::int64_t library_seed = -1;
    // generate
    std::uint64_t seed = 1;
    // eval
    std::string report, png, html, title = "Action recognition";
  };
  auto o = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("recognize", "Action recognition from the MMM (class, score, runner-up; online: labelled intervals)");
  sub->add_option("MOTION", o->motion, "motion file, format by extension (MMM: text, KIT .xml, .bvh; --layout hmc: tracker output, through f1)");
  sub->add_option("--model", o->model, "recognition model JSON (default: the model built with mmmsim)");
  sub->add_option("--layout", o->layout, "layout of a text motion: mmm or hmc")->check(CLI::IsMember({"mmm", "hmc"}));
  sub->add_flag("--json", o->json, "print JSON");
  sub->add_flag("--online", o->online, "online mode: sliding windows over a long motion → labelled time intervals");
  sub->add_option("--step", o->step_s, "online mode: window step in s")->check(CLI::PositiveNumber);

  CLI::App* train = sub->add_subcommand("train", "Train a model from a labelled directory (labels.json: file → class)");
  train->add_option("DIR", o->dir, "directory with labels.json and the motion files");
  train->add_option("--labels", o->labels, "labels file instead of DIR/labels.json (paths relative to DIR)");
  train->add_option("--library", o->library_seed, "the generated action library with this seed (in memory; with or without DIR)");
  train->add_option("--per-class", o->per_class, "with --library: variants per class")->check(CLI::PositiveNumber);
  train->add_option("--actions", o->actions, "with --library: action directories (default scenarios/data, scenarios/actions)");
  train->add_option("--out", o->out, "model JSON to write")->required();
  train->add_option("--method", o->method, "dtw (nearest neighbour) or dba (DTW barycentre per class)")->check(CLI::IsMember({"dtw", "dba"}));
  train->add_option("--joints", o->joints, "feature groups, comma-separated: arms, trunk, head, legs");
  train->add_option("--weight", o->weights, "per-point weight POINT=W (l_hand, r_elbow, neck, head, …); repeatable");
  train->add_option("--rate", o->rate_hz, "feature rate in Hz")->check(CLI::PositiveNumber);
  train->add_option("--length", o->length, "frames each trajectory is resampled to")->check(CLI::Range(4, 1000));
  train->add_option("--band", o->band, "Sakoe–Chiba band half-width, fraction of the length")->check(CLI::Range(0.0, 1.0));
  train->add_flag("--no-mirror", o->no_mirror, "do not put the more active arm on the right (left and right actions differ)");
  train->add_option("--layout", o->layout, "layout of text motions: mmm or hmc")->check(CLI::IsMember({"mmm", "hmc"}));

  CLI::App* generate = sub->add_subcommand("generate", "Write the labelled action library (keyframe actions under random variation)");
  generate->add_option("--out", o->out, "output directory")->required();
  generate->add_option("--seed", o->seed, "random seed");
  generate->add_option("--per-class", o->per_class, "variants per class")->check(CLI::PositiveNumber);
  generate->add_option("--actions", o->actions, "action directories (default scenarios/data, scenarios/actions)");

  CLI::App* eval = sub->add_subcommand("eval", "Accuracy and confusion matrix of a model on a labelled directory");
  eval->add_option("DIR", o->dir, "directory with labels.json")->required();
  eval->add_option("--labels", o->labels, "labels file instead of DIR/labels.json (paths relative to DIR)");
  eval->add_option("--model", o->model, "model JSON (default: the built-in one)");
  eval->add_option("--layout", o->layout, "layout of text motions: mmm or hmc")->check(CLI::IsMember({"mmm", "hmc"}));
  eval->add_option("--json", o->report, "write the results as JSON");
  eval->add_option("--png", o->png, "write the confusion matrix as PNG");
  eval->add_option("--html", o->html, "write an HTML report (confusion matrix, misrecognised motions)");
  eval->add_option("--title", o->title, "title of the PNG and the report");

  addCommand(app, sub, [o, train, generate, eval] {
    converters::FormatOptions fo;
    fo.layout = o->layout;
    if (train->parsed()) {
      rec::RecognizerOptions options;
      options.method = rec::methodByName(o->method);
      options.features.groups.clear();
      std::stringstream groups(o->joints);
      for (std::string g; std::getline(groups, g, ',');)
        if (!g.empty()) options.features.groups.push_back(g);
      for (const std::string& w : o->weights) {
        const size_t eq = w.find('=');
        if (eq == std::string::npos) throw UsageError("--weight expects POINT=W, got '" + w + "'");
        try {
          options.features.weights[w.substr(0, eq)] = std::stod(w.substr(eq + 1));
        } catch (const std::exception&) {
          throw UsageError("--weight: '" + w.substr(eq + 1) + "' is not a number");
        }
      }
      options.features.rate_hz = o->rate_hz;
      options.length = o->length;
      options.band = o->band;
      options.mirror_invariant = !o->no_mirror;
      std::vector<rec::LabelledMotion> motions;
      if (o->dir.empty() && o->library_seed < 0) throw UsageError("recognize train: give DIR (with labels.json) and/or --library SEED");
      if (!o->dir.empty()) motions = rec::readLabelledDirectory(o->dir, fo, o->labels);
      if (o->library_seed >= 0) {
        scenarios::LibraryOptions lo;
        lo.seed = static_cast<std::uint64_t>(o->library_seed);
        lo.per_class = o->per_class;
        for (scenarios::LibraryItem& item : scenarios::generateActionLibrary(actionsFrom(o->actions), lo))
          motions.push_back({std::move(item.motion), item.label, item.file});
      }
      const rec::Model model = rec::train(motions, options);
      rec::writeModel(o->out, model);
      std::cerr << fmt::format("mmmsim recognize train: {} motions, {} classes, {} templates ({}), reject score {:.4f}\n",
                               motions.size(), model.classes.size(), model.templates.size(), rec::methodName(options.method),
                               model.reject_score);
      return 0;
    }
    if (generate->parsed()) {
      scenarios::LibraryOptions lo;
      lo.seed = o->seed;
      lo.per_class = o->per_class;
      const std::vector<scenarios::LibraryItem> items = scenarios::generateActionLibrary(actionsFrom(o->actions), lo);
      scenarios::writeActionLibrary(items, lo, o->out);
      std::cerr << fmt::format("mmmsim recognize generate: {} motions in {} (seed {})\n", items.size(), o->out, o->seed);
      return 0;
    }
    const rec::Recognizer recognizer(loadModel(o->model));
    if (eval->parsed()) {
      for (const std::string& out : {o->report, o->png, o->html})
        if (!out.empty()) ensureNotAnInput(out, {o->labels.empty() ? fs::path(o->dir) / "labels.json" : fs::path(o->labels)});
      const rec::Evaluation e = rec::evaluate(recognizer, rec::readLabelledDirectory(o->dir, fo, o->labels));
      const std::vector<unsigned char> png = rec::confusionPng(e, fmt::format("{}: {:.1f} % ({} of {})", o->title, 100 * e.accuracy(), e.correct(), e.motions.size()));
      std::vector<std::pair<fs::path, std::string>> files;
      if (!o->report.empty()) files.emplace_back(o->report, rec::evaluationJson(e).dump(2) + "\n");
      if (!o->png.empty()) files.emplace_back(o->png, std::string(png.begin(), png.end()));
      if (!o->html.empty()) files.emplace_back(o->html, html(e, o->title, png));
      writeFilesAtomically(files);
      std::cout << fmt::format("{} of {} recognised: {:.1f} %\n", e.correct(), e.motions.size(), 100 * e.accuracy());
      return 0;
    }
    if (o->motion.empty()) throw UsageError("recognize: give MOTION (or a subcommand: train, generate, eval)");
    const Motion motion = rec::readMotionForRecognition(o->motion, fo);
    if (o->online) {
      rec::OnlineOptions oo;
      oo.step_s = o->step_s;
      const std::vector<rec::Segment> segments = recognizer.segment(motion, oo);
      if (o->json) {
        nlohmann::json j = nlohmann::json::array();
        for (const rec::Segment& s : segments) j.push_back({{"t0_s", s.t0_ms / 1000}, {"t1_s", s.t1_ms / 1000}, {"class", s.label}, {"score", s.score}});
        std::cout << j.dump(2) << "\n";
      } else {
        for (const rec::Segment& s : segments)
          std::cout << fmt::format("{:8.2f} {:8.2f}  {:<14} {:.4f}\n", s.t0_ms / 1000, s.t1_ms / 1000, s.label, s.score);
        if (segments.empty()) std::cout << "no action recognised\n";
      }
      return 0;
    }
    const rec::Recognition r = recognizer.recognize(motion);
    if (o->json) {
      const nlohmann::ordered_json j = {{"file", o->motion}, {"class", r.label}, {"score", r.score}, {"runner_up", r.runner_up},
                                        {"runner_up_score", r.runner_up_score}, {"nearest", r.nearest}, {"mirrored", r.mirrored},
                                        {"accepted", r.accepted}, {"templates", recognizer.model().templates.size()},
                                        {"dtw_evaluated", r.dtw_evaluated}};
      std::cout << j.dump(2) << "\n";
    } else {
      std::cout << fmt::format("{}  score {:.4f}  runner-up {} {:.4f}{}\n", r.label, r.score, r.runner_up.empty() ? "-" : r.runner_up,
                               r.runner_up_score, r.accepted ? "" : "  (above the reject score: probably none of the classes)");
    }
    return 0;
  });
}

}  // namespace mmmsim::cli

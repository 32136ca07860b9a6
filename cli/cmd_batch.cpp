// mmmsim batch check|convert|adapt|score (--list LIST | --dir DIR) --out OUT [--jobs K] [--shard I/N] [command options]
// mmmsim batch merge OUT
// Many items in one process: the robot and models are built once and shared by K worker threads;
// each item is the single command's own function (check_command.hpp, …), its result one JSON line
// in OUT/results-I-of-N.jsonl and its reports in OUT/reports/. Resumable, isolated, sharded
// (batch/runner.hpp); `merge` writes OUT/summary.json and OUT/summary.html (batch/merge.hpp).
// Exit 0 when every item of the shard has its result line (whatever the verdicts), 2 on a usage error.
#include <fmt/format.h>

#include <iostream>
#include <mutex>

#include "adapt_command.hpp"
#include "batch_command.hpp"
#include "check_command.hpp"
#include "command.hpp"
#include "convert_command.hpp"
#include "score_command.hpp"
#include "mmmsim/batch/merge.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::cli {
namespace {

using json = nlohmann::ordered_json;

/// Rows of the joint × reason heat map: the joint's MJCF name, for a collision "BodyA × BodyB".
std::string findingSubject(const validate::Violation& v, const validate::RobotCheck& c) {
  if (v.joint >= 0 && static_cast<size_t>(v.joint) < c.trajectory.joints.size()) return c.trajectory.joints[static_cast<size_t>(v.joint)].name;
  if (v.geom_a >= 0 && v.geom_b >= 0) {
    const mjModel& m = *c.robot->model.get();
    auto body = [&](int g) {
      const char* n = mj_id2name(&m, mjOBJ_BODY, m.geom_bodyid[g]);
      return std::string(n ? n : "?");
    };
    return body(v.geom_a) + " × " + body(v.geom_b);
  }
  if (v.site >= 0) return validate::siteName(*c.robot->model.get(), v.site);  // FOOT_SKATING: the foot
  return "(motion)";
}

/// A check's findings as the result line records them: counts per code, and per joint (or body pair).
void recordFindings(const validate::RobotCheck& c, json& fields) {
  const validate::CheckResult& r = c.result;
  json counts = json::object(), by_joint = json::object();
  for (validate::ReasonCode code : validate::kAllReasonCodes)
    if (r.count(code) > 0) counts[std::string(validate::codeName(code))] = r.count(code);
  for (const validate::Violation& v : r.violations) {
    json& row = by_joint[findingSubject(v, c)];
    if (!row.is_object()) row = json::object();
    const std::string code(validate::codeName(v.code));
    row[code] = row.value(code, 0) + 1;
  }
  fields["frames"] = r.frames;
  fields["checked_states"] = r.checked_states;
  fields["counts"] = counts;
  fields["by_joint"] = by_joint;
}

batch::ItemWork checkItem(const CLI::App& sub, const CheckCommandArgs& args, const std::shared_ptr<const validate::Robot>& robot,
                          bool item_html, const batch::Item& item) {
  CheckCommandArgs a = args;
  a.motion = item.path.string();
  a.no_picture = true;  // rendering is one GL context per process, not per worker thread
  const CheckOutcome o = checkMotionFile(sub, a, robot, true, item_html, true);
  batch::ItemWork w;
  w.exit_status = o.exit_code();
  w.verdict = o.checked->result.pass ? "pass" : "fail";
  recordFindings(*o.checked, w.fields);
  if (!o.warnings.empty()) w.fields["warnings"] = o.warnings;
  const std::string report = "reports/" + item.key + ".json", html = item_html ? "reports/" + item.key + ".html" : "";
  w.fields["outputs"] = {{"report", report}};
  if (item_html) w.fields["outputs"]["html"] = html;
  w.files = {{report, o.json}, {html, o.html}};
  return w;
}

/// The file name extension of a converted motion.
std::string formatExtension(const std::string& format) {
  if (format == "kit") return ".xml";
  if (format == "bvh") return ".bvh";
  return ".txt";  // the seed's text format in any layout
}

batch::ItemWork convertItem(const ConvertOptions& options, const std::filesystem::path& out, const batch::Item& item) {
  ConvertOptions o = options;
  o.input = item.path.string();
  const std::string output = "outputs/" + item.key + formatExtension(o.to), flags = "reports/" + item.key + ".flags.json";
  o.output = (out / output).string();
  std::filesystem::create_directories(out / "outputs");
  ConvertOutcome r = convertMotionFile(o);  // writes the output itself, atomically
  batch::ItemWork w;
  w.verdict = "ok";
  w.fields["frames"] = r.frames;
  w.fields["counts"] = json::object();
  if (r.marked) w.fields["counts"]["MARKED_FRAME"] = r.marked;
  if (r.clamped) w.fields["counts"]["CLAMPED_JOINT"] = r.clamped;
  if (!r.warnings.empty()) w.fields["warnings"] = r.warnings;
  w.fields["outputs"] = {{"output", output}, {"report", flags}};
  w.files = {{flags, r.flags.dump(2) + "\n"}};
  return w;
}

batch::ItemWork scoreItem(const ScoreOptions& options, const batch::Item& item) {
  ScoreOptions o = options;
  o.motion = item.path.string();
  const validate::ConverterScore s = scoreMotionFile(o);
  batch::ItemWork w;
  w.verdict = "ok";
  w.fields["frames"] = s.frames;
  w.fields["marked_share"] = s.marked_share;
  w.fields["counts"] = json::object();
  if (s.marked_frames) w.fields["counts"]["MARKED_FRAME"] = s.marked_frames;
  json worst = json::object();  // the largest error per segment, for a glance at the database
  for (const validate::SegmentScore& g : s.segments) worst[g.segment] = g.summary.max;
  w.fields["max_orientation_error_deg"] = worst;
  const std::string report = "reports/" + item.key + ".score.json";
  w.fields["outputs"] = {{"report", report}};
  w.files = {{report, scoreJson(s, o).dump(2) + "\n"}};
  return w;
}

batch::ItemWork adaptItem(const CLI::App& sub, const AdaptArgs& args, const std::shared_ptr<const validate::Robot>& robot, const batch::Item& item) {
  AdaptArgs a = args;
  a.motion = item.path.string();
  const std::string output = "outputs/" + item.key + ".txt", report = "reports/" + item.key + ".adapt.json";
  a.out = output;
  a.no_picture = true;
  const AdaptOutcome o = adaptMotionFile(sub, a, robot, true, false);
  batch::ItemWork w;
  w.exit_status = o.exit_code();
  w.verdict = o.result.pass ? "pass" : "fail";
  // The findings left after adapting (none when it passed); the input's own for the record.
  const validate::RobotCheck& final_check = o.result.output_check.robot ? o.result.output_check : o.result.input_check;
  recordFindings(final_check, w.fields);
  w.fields["input_findings"] = o.result.input_check.result.violations.size();
  w.fields["outputs"] = {{"report", report}};
  if (o.result.pass) w.fields["outputs"]["output"] = output;
  w.files = {{report, o.json}, {o.result.pass ? output : std::string(), o.trajectory}};
  return w;
}

void registerBatchCheck(CLI::App* batch_app) {
  auto b = std::make_shared<BatchArgs>();
  auto a = std::make_shared<CheckCommandArgs>();
  auto item_html = std::make_shared<bool>(false);
  CLI::App* sub = batch_app->add_subcommand("check", "`mmmsim check` over many motions (per item: a result line and OUT/reports/<item>.json)");
  addBatchOptions(sub, *b);
  addCheckCommandOptions(sub, *a);
  sub->add_flag("--item-html", *item_html, "also each item's HTML report, OUT/reports/<item>.html (about 0.5 MB each; without the rendered frame)");
  addCommand(*batch_app, sub, [sub, a, b, item_html] {
    const auto robot = checkCommandRobot(*sub, *a);  // compiled once, shared by the workers
    const bool html = *item_html;
    return runBatchCommand(*sub, *b, "check", [sub, a, robot, html](const batch::Item& item) { return checkItem(*sub, *a, robot, html, item); });
  });
}

void registerBatchConvert(CLI::App* batch_app) {
  auto b = std::make_shared<BatchArgs>();
  auto o = std::make_shared<ConvertOptions>();
  CLI::App* sub = batch_app->add_subcommand("convert", "`mmmsim convert` over many motions (per item: OUT/outputs/<item>.<ext> and its notes)");
  addBatchOptions(sub, *b);
  addConvertOptions(sub, *o);
  addCommand(*batch_app, sub, [sub, o, b] {
    const std::filesystem::path out = b->out;
    return runBatchCommand(*sub, *b, "convert", [o, out](const batch::Item& item) { return convertItem(*o, out, item); });
  });
}

void registerBatchScore(CLI::App* batch_app) {
  auto b = std::make_shared<BatchArgs>();
  auto o = std::make_shared<ScoreOptions>();
  CLI::App* sub = batch_app->add_subcommand("score", "`mmmsim score` over many MMM motions (per item: OUT/reports/<item>.score.json)");
  addBatchOptions(sub, *b);
  addScoreOptions(sub, *o);
  addCommand(*batch_app, sub, [sub, o, b] {
    return runBatchCommand(*sub, *b, "score", [o](const batch::Item& item) { return scoreItem(*o, item); });
  });
}

void registerBatchAdapt(CLI::App* batch_app) {
  auto b = std::make_shared<BatchArgs>();
  auto a = std::make_shared<AdaptArgs>();
  CLI::App* sub = batch_app->add_subcommand("adapt", "`mmmsim adapt` over many human motions (per item: OUT/outputs/<item>.txt when it passes, the report)");
  addBatchOptions(sub, *b);
  addAdaptOptions(sub, *a);
  addCommand(*batch_app, sub, [sub, a, b] {
    const auto robot = adaptCommandRobot(*a);  // compiled once, shared by the workers
    return runBatchCommand(*sub, *b, "adapt", [sub, a, robot](const batch::Item& item) { return adaptItem(*sub, *a, robot, item); });
  });
}

void registerBatchMerge(CLI::App* batch_app) {
  auto out = std::make_shared<std::string>();
  CLI::App* sub = batch_app->add_subcommand("merge", "Merge every shard's results in OUT into OUT/summary.json and OUT/summary.html");
  sub->add_option("OUT", *out, "the batch's output folder")->required();
  addCommand(*batch_app, sub, [out] {
    const json s = batch::mergeResults(*out);
    batch::writeSummary(*out, s);
    std::cout << formatSummaryLine(s) << "\n";
    return 0;
  });
}

}  // namespace

void registerBatch(CLI::App& app) {
  CLI::App* batch_app = app.add_subcommand("batch", "Run check/convert/adapt/score over a database (sharded, resumable), merge the results");
  batch_app->require_subcommand(1);
  registerBatchCheck(batch_app);
  registerBatchConvert(batch_app);
  registerBatchAdapt(batch_app);
  registerBatchScore(batch_app);
  registerBatchMerge(batch_app);
}

}  // namespace mmmsim::cli

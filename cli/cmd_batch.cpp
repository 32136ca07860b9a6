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

#include "batch_command.hpp"
#include "check_command.hpp"
#include "command.hpp"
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
  return "(motion)";
}

batch::ItemWork checkItem(const CLI::App& sub, const CheckCommandArgs& args, const std::shared_ptr<const validate::Robot>& robot,
                          bool item_html, const batch::Item& item) {
  CheckCommandArgs a = args;
  a.motion = item.path.string();
  a.no_picture = true;  // rendering is one GL context per process, not per worker thread
  const CheckOutcome o = checkMotionFile(sub, a, robot, true, item_html, true);
  const validate::CheckResult& r = o.checked->result;
  batch::ItemWork w;
  w.exit_status = o.exit_code();
  w.verdict = r.pass ? "pass" : "fail";
  json counts = json::object(), by_joint = json::object();
  for (validate::ReasonCode code : validate::kAllReasonCodes)
    if (r.count(code) > 0) counts[std::string(validate::codeName(code))] = r.count(code);
  for (const validate::Violation& v : r.violations) {
    json& row = by_joint[findingSubject(v, *o.checked)];
    if (!row.is_object()) row = json::object();
    const std::string code(validate::codeName(v.code));
    row[code] = row.value(code, 0) + 1;
  }
  w.fields["frames"] = r.frames;
  w.fields["checked_states"] = r.checked_states;
  w.fields["counts"] = counts;
  w.fields["by_joint"] = by_joint;
  if (!o.warnings.empty()) w.fields["warnings"] = o.warnings;
  const std::string report = "reports/" + item.key + ".json", html = item_html ? "reports/" + item.key + ".html" : "";
  w.fields["outputs"] = {{"report", report}};
  if (item_html) w.fields["outputs"]["html"] = html;
  w.files = {{report, o.json}, {html, o.html}};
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
  registerBatchMerge(batch_app);
}

}  // namespace mmmsim::cli

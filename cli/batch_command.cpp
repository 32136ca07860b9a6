#include "batch_command.hpp"

#include <fmt/format.h>

#include <iostream>
#include <set>

#include "mmmsim/batch/merge.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::cli {
namespace {
const std::set<std::string> kBatchOptions{"--list", "--dir", "--out", "--jobs", "--shard", "--progress", "--help"};
}

void addBatchOptions(CLI::App* sub, BatchArgs& b) {
  sub->add_option("--list", b.list, "file listing the items, one path a line (relative to the list's folder; # comments)");
  sub->add_option("--dir", b.dir, "every file under this folder is an item (hidden files skipped)");
  sub->add_option("--out", b.out, "output folder: results-I-of-N.jsonl, reports/, summary.json/.html")->required();
  sub->add_option("--jobs", b.jobs, "worker threads")->capture_default_str()->check(CLI::Range(1, 256));
  sub->add_option("--shard", b.shard, "take shard I of N (by a stable hash of each item's path), e.g. $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT")
      ->capture_default_str();
  sub->add_option("--progress", b.progress, "auto (a bar with ETA on a terminal, a line every 10 % otherwise), bar, none")->capture_default_str();
}

nlohmann::ordered_json commandOptions(const CLI::App& sub) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for (const CLI::Option* o : sub.get_options()) {
    const std::string name = o->get_name();
    if (kBatchOptions.count(name) || o->count() == 0) continue;
    const std::vector<std::string>& r = o->results();
    j[name] = r.size() == 1 ? nlohmann::ordered_json(r[0]) : nlohmann::ordered_json(r);
  }
  return j;
}

std::string formatSummaryLine(const nlohmann::ordered_json& s) {
  std::string verdicts, reasons;
  for (const auto& [v, n] : s["verdicts"].items()) verdicts += fmt::format("{}{} {}", verdicts.empty() ? "" : ", ", n.get<long long>(), v);
  for (const auto& r : s["reasons"]) {
    if (reasons.size() > 120) break;
    reasons += fmt::format("{}{} {}", reasons.empty() ? "" : ", ", r["code"].get<std::string>(), r["findings"].get<long long>());
  }
  return fmt::format("{} items: {}{}", s["items"].get<long long>(), verdicts.empty() ? "none" : verdicts, reasons.empty() ? "" : "; reasons: " + reasons);
}

int runBatchCommand(const CLI::App& sub, const BatchArgs& b, const std::string& command, const batch::ItemFunction& work) {
  if (b.list.empty() == b.dir.empty()) throw UsageError("give exactly one of --list and --dir");
  batch::BatchOptions o;
  o.out = b.out;
  o.shard = batch::parseShard(b.shard);
  o.jobs = b.jobs;
  o.command = command;
  o.options = commandOptions(sub);
  if (b.progress == "auto") o.progress = ProgressBar::Mode::Auto;
  else if (b.progress == "bar") o.progress = ProgressBar::Mode::Always;
  else if (b.progress == "none") o.progress = ProgressBar::Mode::Never;
  else throw UsageError("--progress is auto, bar or none, not '" + b.progress + "'");
  const std::vector<batch::Item> all = b.list.empty() ? batch::itemsFromDir(b.dir) : batch::itemsFromList(b.list);
  const batch::BatchStats st = batch::runBatch(batch::itemsOfShard(all, o.shard), o, work);
  std::cout << fmt::format("batch {} shard {}/{}: {} items, {} run ({} errors), {} already done; {:.1f} s\n", command, o.shard.index,
                           o.shard.count, st.items, st.run, st.errors, st.skipped, st.seconds);
  if (o.shard.count == 1) {
    const nlohmann::ordered_json s = batch::mergeResults(o.out);
    batch::writeSummary(o.out, s);
    std::cout << formatSummaryLine(s) << "\n";
  }
  return 0;
}

}  // namespace mmmsim::cli

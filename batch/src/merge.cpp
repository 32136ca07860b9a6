#include "mmmsim/batch/merge.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "mmmsim/batch/result_log.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::batch {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
namespace {

long long findings(const json& line) {
  long long n = 0;
  if (const auto it = line.find("counts"); it != line.end() && it->is_object())
    for (const auto& [code, c] : it->items()) n += c.get<long long>();
  return n;
}

double percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(std::lround(q * static_cast<double>(v.size() - 1)))];
}

json timing(const std::vector<json>& lines) {
  std::vector<double> item_ms;
  double first_ms = INFINITY, last_ms = -INFINITY, total_ms = 0;
  for (const json& l : lines) {
    const double t = l.value("time_ms", 0.0), start = l.value("started_unix_ms", 0.0);
    item_ms.push_back(t);
    total_ms += t;
    first_ms = std::min(first_ms, start);
    last_ms = std::max(last_ms, start + t);
  }
  const double wall_s = lines.empty() ? 0 : (last_ms - first_ms) / 1000.0;
  return {{"item_ms", {{"total", total_ms}, {"mean", item_ms.empty() ? 0 : total_ms / static_cast<double>(item_ms.size())},
                       {"median", percentile(item_ms, 0.5)}, {"p95", percentile(item_ms, 0.95)}, {"max", percentile(item_ms, 1.0)}}},
          {"wall_s", wall_s},
          {"items_per_hour", wall_s > 0 ? static_cast<double>(lines.size()) * 3600.0 / wall_s : 0.0}};
}

}  // namespace

json summarize(const std::vector<json>& all_lines, size_t worst_count) {
  // The latest line per input.
  std::map<std::string, json> latest;
  for (const json& l : all_lines) {
    if (!l.contains("verdict") || !l.contains("input")) continue;
    json& slot = latest[l["input"].get<std::string>()];
    if (slot.is_null() || l.value("started_unix_ms", 0LL) >= slot.value("started_unix_ms", 0LL)) slot = l;
  }
  std::vector<json> lines;
  for (auto& [input, l] : latest) lines.push_back(l);

  json verdicts = json::object(), exit_status = json::object(), commands = json::array();
  std::map<std::string, std::pair<long long, long long>> per_code;          // code → (findings, items)
  std::map<std::string, std::map<std::string, long long>> heat;             // joint → code → findings
  std::map<std::string, long long> row_items;                               // joint → items with a finding there
  json errors = json::array();
  for (const json& l : lines) {
    const std::string v = l["verdict"].get<std::string>();
    verdicts[v] = verdicts.value(v, 0) + 1;
    const std::string e = std::to_string(l.value("exit_status", -1));
    exit_status[e] = exit_status.value(e, 0) + 1;
    const std::string cmd = l.value("command", "");
    if (std::find(commands.begin(), commands.end(), cmd) == commands.end()) commands.push_back(cmd);
    if (const auto it = l.find("counts"); it != l.end() && it->is_object())
      for (const auto& [code, c] : it->items()) {
        if (c.get<long long>() == 0) continue;
        per_code[code].first += c.get<long long>();
        per_code[code].second += 1;
      }
    if (const auto it = l.find("by_joint"); it != l.end() && it->is_object())
      for (const auto& [joint, codes] : it->items()) {
        row_items[joint] += 1;
        for (const auto& [code, c] : codes.items()) heat[joint][code] += c.get<long long>();
      }
    if (l.contains("error")) errors.push_back({{"input", l["input"]}, {"error", l["error"]}});
  }

  std::vector<std::pair<std::string, std::pair<long long, long long>>> codes(per_code.begin(), per_code.end());
  std::stable_sort(codes.begin(), codes.end(), [](const auto& a, const auto& b) { return a.second.first > b.second.first; });
  json reasons = json::array(), code_names = json::array();
  for (const auto& [code, fi] : codes) {
    reasons.push_back({{"code", code}, {"findings", fi.first}, {"items", fi.second}});
    code_names.push_back(code);
  }
  std::vector<std::pair<std::string, long long>> rows;
  for (const auto& [joint, m] : heat) {
    long long total = 0;
    for (const auto& [c, n] : m) total += n;
    rows.emplace_back(joint, total);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const auto& a, const auto& b) { return a.second > b.second; });
  json heat_rows = json::array();
  for (const auto& [joint, total] : rows) {
    json counts = json::array();
    for (const auto& [code, fi] : codes) counts.push_back(heat[joint].count(code) ? heat[joint][code] : 0);
    heat_rows.push_back({{"name", joint}, {"findings", total}, {"items", row_items[joint]}, {"counts", counts}});
  }

  // Worst: failed items by their number of findings (ties by input).
  std::vector<const json*> failed;
  for (const json& l : lines)
    if (l.value("exit_status", 0) == 1) failed.push_back(&l);
  std::stable_sort(failed.begin(), failed.end(), [](const json* a, const json* b) { return findings(*a) > findings(*b); });
  json worst = json::array();
  for (size_t i = 0; i < std::min(worst_count, failed.size()); ++i) {
    const json& l = *failed[i];
    json w{{"input", l["input"]}, {"findings", findings(l)}, {"counts", l.value("counts", json::object())}};
    if (l.contains("outputs")) w["outputs"] = l["outputs"];
    worst.push_back(w);
  }

  json s;
  s["commands"] = commands;
  s["items"] = lines.size();
  s["verdicts"] = verdicts;
  s["exit_status"] = exit_status;
  s["reasons"] = reasons;
  s["heatmap"] = {{"codes", code_names}, {"rows", heat_rows}};
  s["worst"] = worst;
  s["errors"] = errors;
  s["timing"] = timing(lines);
  return s;
}

json mergeResults(const fs::path& out, size_t worst_count) {
  std::vector<json> lines;
  std::vector<fs::path> files;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(out, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind("results-", 0) == 0 && e.path().extension() == ".jsonl") files.push_back(e.path());
  }
  if (files.empty()) throw InputError(out.string() + ": no results-*.jsonl to merge (run `mmmsim batch …` first)");
  std::sort(files.begin(), files.end());
  json shard_files = json::array();
  for (const fs::path& f : files) {
    std::vector<json> l = readResultLines(f);
    shard_files.push_back({{"file", f.filename().string()}, {"lines", l.size()}});
    lines.insert(lines.end(), std::make_move_iterator(l.begin()), std::make_move_iterator(l.end()));
  }
  json s = summarize(lines, worst_count);
  s["timing"]["shards"] = shard_files;
  return s;
}

void writeSummary(const fs::path& out, const json& summary) {
  writeFilesAtomically({{out / "summary.json", summary.dump(2) + "\n"}, {out / "summary.html", summaryHtml(summary)}});
}

}  // namespace mmmsim::batch

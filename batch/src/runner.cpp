#include "mmmsim/batch/runner.hpp"

#include <fmt/format.h>

#include <atomic>
#include <chrono>
#include <mutex>
#include <set>
#include <thread>

#include "mmmsim/batch/result_log.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::batch {
namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
namespace {

constexpr int kMaxStarts = 2;  // a third start of an unfinished item is not attempted

long long unixMs() {
  return std::chrono::duration_cast<std::chrono::milliseconds>(std::chrono::system_clock::now().time_since_epoch()).count();
}

/// Temporary files writeFileAtomically left when the process was killed mid-write, for this
/// shard's items only (other shards may be writing into the same OUT right now).
void removeStaleTemporaries(const fs::path& out, const std::vector<Item>& items) {
  std::set<std::string> keys;
  for (const Item& i : items) keys.insert(i.key);
  std::error_code ec;
  for (auto it = fs::recursive_directory_iterator(out, ec); it != fs::recursive_directory_iterator(); it.increment(ec)) {
    if (ec) break;
    const std::string name = it->path().filename().string();
    const size_t tmp = name.rfind(".tmp.");
    if (name.size() < 2 || name[0] != '.' || tmp == std::string::npos) continue;
    const std::string target = name.substr(1, tmp - 1);  // ".<key>.<ext…>.tmp.XXXXXX" → "<key>.<ext…>"
    for (size_t dot = target.find('.'); dot != std::string::npos; dot = target.find('.', dot + 1))
      if (keys.count(target.substr(0, dot))) {
        fs::remove(it->path(), ec);
        break;
      }
  }
}

}  // namespace

std::string optionsHash(const std::string& command, const json& options) {
  return fmt::format("fnv1a64:{:016x}", stableHash(command + "\n" + options.dump()));
}

std::string errorMessage(const std::exception& e) {
  if (dynamic_cast<const InputError*>(&e)) return std::string("input error: ") + e.what();
  if (dynamic_cast<const UsageError*>(&e)) return std::string("usage error: ") + e.what();
  return std::string("error: ") + e.what();
}

fs::path resultsPath(const fs::path& out, const Shard& shard) { return out / ("results-" + shard.name() + ".jsonl"); }

BatchStats runBatch(const std::vector<Item>& items, const BatchOptions& o, const ItemFunction& work) {
  const auto t0 = std::chrono::steady_clock::now();
  fs::create_directories(o.out);
  removeStaleTemporaries(o.out, items);
  ResultLog results(resultsPath(o.out, o.shard));
  ResultLog started(o.out / ("started-" + o.shard.name() + ".jsonl"));
  const std::string options_hash = optionsHash(o.command, o.options);

  // Content hashes first (cheap next to the work): they decide what is left to do.
  std::vector<std::string> hashes(items.size());
  std::vector<size_t> todo;
  BatchStats stats;
  stats.items = static_cast<int>(items.size());
  for (size_t i = 0; i < items.size(); ++i) {
    try {
      hashes[i] = contentHash(items[i].path);
    } catch (const std::exception&) {
      hashes[i] = "unreadable";  // the work reports why, as the single command would
    }
    if (results.count(items[i].input, hashes[i], options_hash) > 0) ++stats.skipped;
    else todo.push_back(i);
  }

  ProgressBar bar("batch " + o.command + " " + o.shard.name(), static_cast<long>(todo.size()), o.progress, stderr, 10);
  bar.setUnit("items");
  std::mutex bar_mutex;
  std::atomic<size_t> next{0};
  std::atomic<int> done{0}, errors{0};

  auto runOne = [&](size_t i) {
    const Item& item = items[i];
    json line;
    line["input"] = item.input;
    line["content_hash"] = hashes[i];
    line["options_hash"] = options_hash;
    line["command"] = o.command;
    line["options"] = o.options;
    line["shard"] = fmt::format("{}/{}", o.shard.index, o.shard.count);
    const long long start_ms = unixMs();
    const auto t_item = std::chrono::steady_clock::now();
    ItemWork w;
    const int starts = started.count(item.input, hashes[i], options_hash);
    if (starts >= kMaxStarts) {
      w.exit_status = 2;
      w.verdict = "error";
      w.error = fmt::format("error: the item was started {} times and never finished (it crashed or the process was killed); not run again", starts);
    } else {
      started.append(json{{"input", item.input}, {"content_hash", hashes[i]}, {"options_hash", options_hash}, {"started_unix_ms", start_ms}});
      try {
        w = work(item);
        writeFilesAtomically([&] {
          std::vector<std::pair<fs::path, std::string>> files;
          for (auto& [name, contents] : w.files) {
            if (name.empty()) continue;  // an output not asked for
            files.emplace_back(o.out / name, std::move(contents));
            fs::create_directories(files.back().first.parent_path());
          }
          return files;
        }());
      } catch (const std::exception& e) {
        w = ItemWork{};
        w.exit_status = 2;
        w.verdict = "error";
        w.error = errorMessage(e);
      }
    }
    line["exit_status"] = w.exit_status;
    line["verdict"] = w.verdict;
    if (!w.error.empty()) line["error"] = w.error;
    for (auto& [k, v] : w.fields.items()) line[k] = v;
    line["started_unix_ms"] = start_ms;
    line["time_ms"] = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t_item).count();
    results.append(line);
    if (w.exit_status == 2) ++errors;
    const int n = ++done;
    std::lock_guard lock(bar_mutex);
    bar.update(n);
  };

  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<size_t>(todo.size(), 1))));
  std::vector<std::thread> workers;
  for (int j = 0; j < jobs; ++j)
    workers.emplace_back([&] {
      for (size_t k = next++; k < todo.size(); k = next++) runOne(todo[k]);
    });
  for (std::thread& t : workers) t.join();
  bar.finish();
  stats.run = done;
  stats.errors = errors;
  stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return stats;
}

}  // namespace mmmsim::batch

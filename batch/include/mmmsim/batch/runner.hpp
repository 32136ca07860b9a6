#pragma once
// Runs one shard of a batch: `jobs` worker threads take the shard's items in order, skip those
// whose result line exists for the same content hash and options, call the per-item work, write
// its files atomically into OUT and then append its result line (OUT/results-I-of-N.jsonl). An
// exception in one item is that item's error line ("input error: …", as the CLI prints it); the
// batch goes on. An item that was started twice without finishing (it crashed the process, or the
// process was killed twice while it ran) is recorded as an error instead of being run a third time.
// The per-item work is the caller's (cli/cmd_batch.cpp): this library knows no command.
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

#include "mmmsim/batch/items.hpp"
#include "mmmsim/core/progress_bar.hpp"

namespace mmmsim::batch {

/// What one item's work produced.
struct ItemWork {
  int exit_status = 0;     ///< the single command's exit code: 0 ok/pass, 1 fail, 2 input or usage error
  std::string verdict;     ///< "pass", "fail", "ok" or "error"
  std::string error;       ///< exit 2: the CLI's message ("input error: FILE:LINE: …")
  nlohmann::ordered_json fields = nlohmann::ordered_json::object();  ///< command-specific: counts, by_joint, frames, warnings, outputs, …
  std::vector<std::pair<std::string, std::string>> files;  ///< (path relative to OUT, contents): written all or none before the line
};
using ItemFunction = std::function<ItemWork(const Item& item)>;

struct BatchOptions {
  std::filesystem::path out;              ///< output folder (created)
  Shard shard;
  int jobs = 1;                           ///< worker threads (≥ 1)
  std::string command;                    ///< "check", "convert", …: recorded and part of the options hash
  nlohmann::ordered_json options;         ///< the command's options as given: recorded, hashed
  ProgressBar::Mode progress = ProgressBar::Mode::Auto;
};

struct BatchStats {
  int items = 0;    ///< in this shard
  int skipped = 0;  ///< result line already there (same content and options)
  int run = 0;      ///< done now (including errors)
  int errors = 0;   ///< of those run: exit status 2
  double seconds = 0;
};

/// "sha-like" key of (command, options, version): equal options give equal keys.
std::string optionsHash(const std::string& command, const nlohmann::ordered_json& options);

/// The message the CLI prints for this exception, without "mmmsim: ": "input error: …",
/// "usage error: …" or "error: …".
std::string errorMessage(const std::exception& e);

/// OUT/results-I-of-N.jsonl.
std::filesystem::path resultsPath(const std::filesystem::path& out, const Shard& shard);

/// Runs the items of `shard_items` (already the shard's) as described above.
BatchStats runBatch(const std::vector<Item>& shard_items, const BatchOptions& options, const ItemFunction& work);

}  // namespace mmmsim::batch

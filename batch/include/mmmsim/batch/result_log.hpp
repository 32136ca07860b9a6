#pragma once
// An append-only JSON-lines file (one object per line) that survives a kill: each line goes out
// in one write(2) on an O_APPEND descriptor, and opening the log cuts a last line left without
// its newline by a killed process, so a rerun never appends to a fragment. The lines are the
// batch's results (OUT/results-I-of-N.jsonl) and its start markers (OUT/started-I-of-N.jsonl).
#include <filesystem>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <string>
#include <tuple>
#include <vector>

namespace mmmsim::batch {

class ResultLog {
 public:
  /// Opens (creating) the log and indexes its complete lines by (input, content_hash, options_hash).
  explicit ResultLog(std::filesystem::path path);
  ResultLog(const ResultLog&) = delete;
  ResultLog& operator=(const ResultLog&) = delete;
  ~ResultLog();

  /// How many lines the log holds for this item with this content and these options.
  int count(const std::string& input, const std::string& content_hash, const std::string& options_hash) const;
  /// Appends one line (thread-safe); std::runtime_error on a failed write.
  void append(const nlohmann::ordered_json& line);
  const std::filesystem::path& path() const { return path_; }

 private:
  using Key = std::tuple<std::string, std::string, std::string>;
  std::filesystem::path path_;
  int fd_ = -1;
  mutable std::mutex mutex_;
  std::map<Key, int> counts_;
};

/// The complete lines of a log that parse as JSON objects (a fragment or a foreign line is skipped).
std::vector<nlohmann::ordered_json> readResultLines(const std::filesystem::path& path);

}  // namespace mmmsim::batch

#pragma once
// Merges the result lines of every shard in OUT (results-*.jsonl) into one summary: verdict
// counts, reason codes by frequency, a joint × reason heat map across the database, the worst
// items with links to their reports, the items in error with their messages, and timing
// figures. When an item has several lines (a rerun with other options or content), the latest
// counts. Everything but "timing" depends only on the results, not on how they were sharded.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace mmmsim::batch {

/// The summary of these result lines (see above; keys in batch/README.md).
nlohmann::ordered_json summarize(const std::vector<nlohmann::ordered_json>& lines, size_t worst_count = 20);

/// summarize() over OUT/results-*.jsonl; InputError when OUT holds none.
nlohmann::ordered_json mergeResults(const std::filesystem::path& out, size_t worst_count = 20);

/// A self-contained HTML page of the summary; links are relative to OUT.
std::string summaryHtml(const nlohmann::ordered_json& summary);

/// OUT/summary.json and OUT/summary.html, both or neither.
void writeSummary(const std::filesystem::path& out, const nlohmann::ordered_json& summary);

}  // namespace mmmsim::batch

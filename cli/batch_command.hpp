#pragma once
// What every `mmmsim batch <command>` shares: the item and shard options, the command's options
// as recorded in each result line, and running the items through batch::runBatch.
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>

#include "mmmsim/batch/runner.hpp"

namespace mmmsim::cli {

struct BatchArgs {
  std::string list, dir, out, shard = "0/1", progress = "auto";
  int jobs = 1;
};

/// --list, --dir, --out, --jobs, --shard, --progress.
void addBatchOptions(CLI::App* sub, BatchArgs& args);

/// The options given to `sub` other than the batch's own, by name (what the results record and
/// the resume compares).
nlohmann::ordered_json commandOptions(const CLI::App& sub);

/// Lists the items, takes the shard, runs them; with one shard (N = 1) writes the summary too.
/// Prints one line of counts; returns 0.
int runBatchCommand(const CLI::App& sub, const BatchArgs& args, const std::string& command, const batch::ItemFunction& work);

/// "200 items: 150 pass, 40 fail, 10 error; top reasons: JOINT_LIMIT 120, …".
std::string formatSummaryLine(const nlohmann::ordered_json& summary);

}  // namespace mmmsim::cli

// mmmsim scenario run [FILES…] [--report out.json]: the checker's regression suite — runs each
// scenario (MMM keyframes → f2 → check) and compares with its expected verdict and reason codes;
// exit 1 on any mismatch. Without FILES: every scenarios/data/*.json below the working directory.
// mmmsim scenario motion FILE --out motion.txt: writes a scenario's MMM motion (seed format).
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/scenarios/runner.hpp"

namespace mmmsim::cli {

void registerScenario(CLI::App& app) {
  CLI::App* sub = app.add_subcommand("scenario", "Scenarios: the pre-flight checker's regression suite");
  sub->require_subcommand(1);

  struct RunArgs {
    std::vector<std::string> files;
    std::string report;
    bool verbose = false;
  };
  auto r = std::make_shared<RunArgs>();
  CLI::App* run = sub->add_subcommand("run", "Run scenarios and compare with their expected verdicts (exit 1 on any mismatch)");
  run->add_option("FILES", r->files, "scenario files (default: scenarios/data/*.json, relative to the working directory)");
  run->add_option("--report", r->report, "write the outcomes as JSON here");
  run->add_flag("-v,--verbose", r->verbose, "print each scenario's check summary");
  addCommand(app, run, [r] {
    std::vector<std::filesystem::path> files(r->files.begin(), r->files.end());
    if (files.empty()) files = scenarios::scenarioFiles("scenarios/data");
    if (files.empty()) throw InputError("no scenario files");
    if (!r->report.empty()) ensureNotAnInput(r->report, files);
    std::vector<scenarios::ScenarioOutcome> outcomes;
    for (const auto& f : files) outcomes.push_back(scenarios::runScenarioFile(f));  // input errors: exit 2, nothing written
    int mismatched = 0;
    nlohmann::ordered_json j = nlohmann::ordered_json::array();
    for (const auto& o : outcomes) {
      std::string codes;
      for (const std::string& c : o.codes) codes += (codes.empty() ? "" : " ") + c;
      std::cout << fmt::format("{:<5} {:<16} expected {:<4} got {:<4} {}\n", o.matches() ? "ok" : "WRONG", o.name,
                               o.expected_pass ? "pass" : "fail", o.result.pass ? "pass" : "fail", codes);
      for (const std::string& m : o.mismatches) std::cout << "        " << m << "\n";
      if (r->verbose) std::cout << o.summary;
      mismatched += !o.matches();
      j.push_back({{"name", o.name}, {"file", o.source.string()}, {"expected", o.expected_pass ? "pass" : "fail"},
                   {"verdict", o.result.pass ? "pass" : "fail"}, {"codes", o.codes}, {"frames", o.result.frames},
                   {"matches", o.matches()}, {"mismatches", o.mismatches}});
    }
    std::cout << fmt::format("{} of {} scenarios as expected\n", outcomes.size() - mismatched, outcomes.size());
    if (!r->report.empty()) writeFileAtomically(r->report, j.dump(2) + "\n");
    return mismatched == 0 ? 0 : 1;
  });

  struct MotionArgs {
    std::string file, out;
  };
  auto m = std::make_shared<MotionArgs>();
  CLI::App* motion = sub->add_subcommand("motion", "Write a scenario's MMM motion (minimum-jerk keyframes) in the seed's text format");
  motion->add_option("FILE", m->file, "scenario .json")->required();
  motion->add_option("--out", m->out, "output motion file (seed text format, MMM layout)")->required();
  addCommand(app, motion, [m] {
    ensureNotAnInput(m->out, {m->file});
    const scenarios::Scenario s = scenarios::loadScenario(m->file, mmmLayout());
    writeMotionText(m->out, scenarios::scenarioMotion(s, mmmLayout()));
    return 0;
  });
}

}  // namespace mmmsim::cli

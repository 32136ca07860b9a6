#pragma once
// Each `mmmsim` subcommand lives in its own cmd_*.cpp and registers itself here. A command's
// run function returns the process exit code: 0 success, 1 a check failed, 2 usage/input error.
#include <CLI/CLI.hpp>
#include <functional>

namespace mmmsim::cli {

/// Registers a subcommand; `run` is called when it is selected and returns the exit code.
/// InputError, UsageError and other exceptions thrown by `run` become exit code 2.
void addCommand(CLI::App& app, CLI::App* sub, std::function<int()> run);

// One per cmd_*.cpp file.
void registerInfo(CLI::App& app);
void registerModels(CLI::App& app);
void registerConvert(CLI::App& app);
void registerScore(CLI::App& app);
void registerCheck(CLI::App& app);
void registerAdapt(CLI::App& app);
void registerScenario(CLI::App& app);
void registerMarkers(CLI::App& app);
void registerFit(CLI::App& app);
void registerRender(CLI::App& app);
void registerRenderModel(CLI::App& app);
void registerView(CLI::App& app);
void registerTrack(CLI::App& app);
void registerRenderSuite(CLI::App& app);
void registerBatch(CLI::App& app);
void registerRecognize(CLI::App& app);

}  // namespace mmmsim::cli

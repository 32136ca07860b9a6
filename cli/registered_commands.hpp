#pragma once
// The list of subcommands compiled into mmmsim; add a line when you add a cmd_*.cpp.
#include "command.hpp"

namespace mmmsim::cli {
inline void registerAll(CLI::App& app) {
  registerInfo(app);
  registerModels(app);
  registerMarkers(app);
  registerFit(app);
  registerRender(app);
}
}  // namespace mmmsim::cli

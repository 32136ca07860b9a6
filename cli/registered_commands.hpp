#pragma once
// The list of subcommands compiled into mmmsim; add a line when you add a cmd_*.cpp.
#include "command.hpp"

namespace mmmsim::cli {
inline void registerAll(CLI::App& app) {
  registerInfo(app);
  registerCheck(app);
  registerAdapt(app);
  registerScenario(app);
  registerModels(app);
  registerConvert(app);
  registerScore(app);
  registerMarkers(app);
  registerFit(app);
  registerRender(app);
  registerRenderModel(app);
  registerView(app);
  registerTrack(app);
  registerRenderSuite(app);
  registerBatch(app);
  registerRecognize(app);
}
}  // namespace mmmsim::cli

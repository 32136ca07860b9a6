// mmmsim info FILE [--layout L] [--json]: frames, duration, sample rate, per-joint range.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "layouts.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::cli {

void registerInfo(CLI::App& app) {
  struct Options {
    std::string file;
    std::string layout = "mmm";
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a motion file: frames, duration, rate, per-joint min/max");
  sub->add_option("FILE", opt->file, "motion in the seed's text format")->required();
  sub->add_option("--layout", opt->layout, "joint layout of the file: mmm, hmc, armar3")->capture_default_str();
  sub->add_flag("--json", opt->json, "print one JSON object instead of text");
  addCommand(app, sub, [opt] {
    const LayoutPtr layout = layoutByName(opt->layout);
    const Motion motion = readMotionText(opt->file, layout);
    const TimingInfo timing = timingOf(motion);
    const auto mins = motion.frames.colwise().minCoeff();
    const auto maxs = motion.frames.colwise().maxCoeff();
    if (opt->json) {
      nlohmann::ordered_json j;
      j["file"] = opt->file;
      j["layout"] = layout->name();
      j["frames"] = motion.frameCount();
      j["dof"] = layout->dof();
      j["duration_ms"] = timing.duration_ms;
      j["rate_hz"] = timing.rate_hz;
      j["regular"] = timing.regular;
      j["min_step_ms"] = timing.min_step_ms;
      j["max_step_ms"] = timing.max_step_ms;
      nlohmann::ordered_json joints = nlohmann::ordered_json::object();
      for (int i = 0; i < layout->dof(); ++i)
        joints[layout->componentName(i)] = {{"min", mins[i]}, {"max", maxs[i]}};
      j["joints"] = joints;
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << fmt::format("{}: layout {} ({} DoF), {} frames, {:.3f} s, {:.3f} Hz ({})\n", opt->file, layout->name(),
                             layout->dof(), motion.frameCount(), timing.duration_ms / 1000.0, timing.rate_hz,
                             timing.regular ? "regular" : fmt::format("irregular: steps {}..{} ms", timing.min_step_ms, timing.max_step_ms));
    for (int i = 0; i < layout->dof(); ++i) {
      const bool mm = layout->componentKind(i) == JointKind::Translation;
      std::cout << fmt::format("  {:<14} min {:>12.6g} max {:>12.6g} {}\n", layout->componentName(i), mins[i], maxs[i], mm ? "mm" : "rad");
    }
    return 0;
  });
}

}  // namespace mmmsim::cli

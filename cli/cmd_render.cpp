// mmmsim render SCENARIO --out DIR [--frames N] [--seed S] [--depth] [--segmentation] [--gl B]:
// renders a stereo scenario into left/right PNGs, calibration.yml and ground truth.
#include <fmt/format.h>

#include <iostream>

#include "command.hpp"
#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/render/sequence_renderer.hpp"
#include "mmmsim/render/stereo_scenario.hpp"

namespace mmmsim::cli {
namespace {

/// A scenario's `motion.file` in any format `convert` reads (text, KIT XML, BVH through its mapping).
render::MotionFileContent readScenarioMotionFile(const std::filesystem::path& path) {
  converters::MotionRead read = converters::readMotionAnyDetailed(path, converters::MotionFormat::Auto);
  for (const std::string& w : read.warnings) std::cerr << "mmmsim: warning: " << path.string() << ": " << w << "\n";
  return {std::move(read.motion), read.height_m};
}

}  // namespace

void registerRender(CLI::App& app) {
  struct Options {
    std::string scenario, out, gl = "auto";
    int frames = 0;
    std::uint64_t seed = 0;
    bool depth = false, segmentation = false, quiet = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "render", "Render a stereo scenario (scenarios/stereo/*.json): left/right PNGs, calibration.yml, ground truth");
  sub->add_option("SCENARIO", opt->scenario, "stereo scenario file (JSON)")->required()->check(CLI::ExistingFile);
  sub->add_option("--out", opt->out, "output directory (created)")->required();
  sub->add_option("--frames", opt->frames, "number of frames (default: the scenario's)")->check(CLI::NonNegativeNumber);
  sub->add_option("--seed", opt->seed, "seed of the image noise (same seed → byte-identical files)");
  sub->add_flag("--depth", opt->depth, "also write 16-bit depth PNGs (z-depth in mm)");
  sub->add_flag("--segmentation", opt->segmentation, "also write 16-bit segmentation PNGs (geom id + 1)");
  sub->add_option("--gl", opt->gl, "OpenGL back end: auto (GLFW with DISPLAY, else EGL), glfw, egl")
      ->check(CLI::IsMember({"auto", "glfw", "egl"}));
  sub->add_flag("--quiet", opt->quiet, "no progress bar or summary");
  addCommand(app, sub, [opt] {
    const render::StereoScenario scenario = render::loadStereoScenario(opt->scenario, readScenarioMotionFile);
    render::SequenceOptions options;
    options.out_dir = opt->out;
    options.frames = opt->frames;
    options.seed = opt->seed;
    options.depth = opt->depth;
    options.segmentation = opt->segmentation;
    options.backend = render::parseGlBackend(opt->gl);
    options.progress = opt->quiet ? ProgressBar::Mode::Never : ProgressBar::Mode::Auto;
    options.to_hmc = [](const Motion& mmm_world) { return converters::mmmToHmc(mmm_world, converters::HmcRanges{}); };
    const render::SequenceSummary summary = render::renderSequence(scenario, options);
    if (!opt->quiet)
      std::cerr << fmt::format("mmmsim render: {} frame pairs of '{}' in {:.1f} s → {}\n", summary.frames, scenario.name,
                               summary.seconds, opt->out);
    return 0;
  });
}

}  // namespace mmmsim::cli

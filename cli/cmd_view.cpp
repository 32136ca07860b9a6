// mmmsim view MOTION [--robot armar3] [--video out.mp4]: replays an MMM motion (seed text format)
// on the MMM and, side by side, its ARMAR-III conversion (f2), collisions highlighted; in a GLFW
// window, or recorded headless into a video.
#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "command.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/render/motion_view.hpp"
#include "mmmsim/render/viewer.hpp"

namespace mmmsim::cli {

void registerView(CLI::App& app) {
  struct Options {
    std::string motion, robot, video, gl = "auto";
    double height_m = kDefaultBodyHeight_m, speed = 1.0, fps = 0;
    int width = 1280, pixels_high = 720, quit_after = 0;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "view", "Replay an MMM motion on the MMM and its ARMAR-III conversion side by side, collisions highlighted");
  sub->add_option("MOTION", opt->motion, "MMM motion in the seed's text format (52 values + time in ms per frame)")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--robot", opt->robot, "also show the motion converted to this robot (f2)")->check(CLI::IsMember({"armar3"}));
  sub->add_option("--video", opt->video, "record the view headless into this .mp4 (or .avi) instead of opening a window");
  sub->add_option("--height", opt->height_m, "body height of the MMM model [m]")->check(CLI::Range(0.5, 2.5));
  sub->add_option("--fps", opt->fps, "video frame rate (default: the motion's, at most 60)")->check(CLI::NonNegativeNumber);
  sub->add_option("--speed", opt->speed, "window playback speed (1 = real time)")->check(CLI::PositiveNumber);
  sub->add_option("--width", opt->width, "window/video width [px]")->check(CLI::Range(64, 4096));
  sub->add_option("--pixels-high", opt->pixels_high, "window/video height [px]")->check(CLI::Range(64, 4096));
  sub->add_option("--gl", opt->gl, "OpenGL back end for --video: auto, glfw, egl (the window needs glfw)")
      ->check(CLI::IsMember({"auto", "glfw", "egl"}));
  sub->add_option("--quit-after", opt->quit_after, "close the window after N drawn frames (for tests)")->group("");
  addCommand(app, sub, [opt] {
    if (!opt->video.empty()) ensureNotAnInput(opt->video, {opt->motion});
    Motion mmm = readMotionText(opt->motion, mmmLayout());
    models::MmmParams mmm_params;
    mmm_params.height_m = opt->height_m;
    const models::ModelDescription human = models::buildMmm(mmm_params);
    std::optional<std::pair<models::ModelDescription, Motion>> robot;
    if (opt->robot == "armar3") {
      models::ModelDescription armar = models::buildArmar3();
      Motion converted = converters::MmmToArmar(armar).convert(mmm);
      robot.emplace(std::move(armar), std::move(converted));
    }
    render::MotionView view(human, std::move(mmm), std::move(robot));
    render::ViewerOptions options;
    options.width = opt->width;
    options.height = opt->pixels_high;
    options.speed = opt->speed;
    options.backend = render::parseGlBackend(opt->gl);
    options.quit_after_frames = opt->quit_after;
    if (!opt->video.empty()) {
      const int frames = render::recordVideo(view, opt->video, options, opt->fps);
      std::cerr << fmt::format("mmmsim view: {} video frames → {}\n", frames, opt->video);
      return 0;
    }
    render::runViewer(view, options);
    return 0;
  });
}

}  // namespace mmmsim::cli

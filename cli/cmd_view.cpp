// mmmsim view MOTION [--robot armar3 | --robot g1 --robot-mjcf scene.xml] [--video out.mp4]:
// replays an MMM motion on the MMM and, side by side, its conversion to the robot (ARMAR-III: f2;
// a robot definition: the generic retargeting), collisions highlighted; in a GLFW window, or
// recorded headless into a video.
#include <fmt/format.h>

#include <iostream>
#include <optional>

#include "check_args.hpp"
#include "command.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/render/motion_view.hpp"
#include "mmmsim/render/viewer.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim::cli {

void registerView(CLI::App& app) {
  struct Options {
    std::string motion, robot, robot_mjcf, video, gl = "auto";
    double height_m = kDefaultBodyHeight_m, speed = 1.0, fps = 0;
    int width = 1280, pixels_high = 720, quit_after = 0;
    bool height_given = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand(
      "view", "Replay an MMM motion on the MMM and its robot conversion (ARMAR-III, G1, …) side by side, collisions highlighted");
  sub->add_option("MOTION", opt->motion, "MMM motion: the seed's text format (52 values + time in ms per frame), KIT MMM XML, BVH or a scenario .json")
      ->required()
      ->check(CLI::ExistingFile);
  sub->add_option("--robot", opt->robot, "also show the motion on this robot: armar3 (f2), g1 or a robot definition .json (generic retargeting, needs --robot-mjcf)");
  sub->add_option("--robot-mjcf", opt->robot_mjcf, "the MJCF of a robot given by a definition (G1: its scene.xml)");
  sub->add_option("--video", opt->video, "record the view headless into this .mp4 (or .avi) instead of opening a window");
  sub->add_option_function<double>("--height", [opt](double h) { opt->height_m = h, opt->height_given = true; }, "body height of the MMM model [m] (default: the file's, else 1.75)")
      ->check(CLI::Range(0.5, 2.5));
  sub->add_option("--fps", opt->fps, "video frame rate (default: the motion's, at most 60)")->check(CLI::NonNegativeNumber);
  sub->add_option("--speed", opt->speed, "window playback speed (1 = real time)")->check(CLI::PositiveNumber);
  sub->add_option("--width", opt->width, "window/video width [px]")->check(CLI::Range(64, 4096));
  sub->add_option("--pixels-high", opt->pixels_high, "window/video height [px]")->check(CLI::Range(64, 4096));
  sub->add_option("--gl", opt->gl, "OpenGL back end for --video: auto, glfw, egl (the window needs glfw)")
      ->check(CLI::IsMember({"auto", "glfw", "egl"}));
  sub->add_option("--quit-after", opt->quit_after, "close the window after N drawn frames (for tests)")->group("");
  addCommand(app, sub, [opt] {
    if (!opt->video.empty()) ensureNotAnInput(opt->video, {opt->motion, opt->robot_mjcf});
    std::string read_as;
    std::optional<double> file_height_m;
    Motion mmm = readCheckInput(opt->motion, "mmm", mmmLayout(), read_as, nullptr, &file_height_m);
    if (read_as != "mmm") throw UsageError(opt->motion + ": view takes an MMM motion");
    models::MmmParams mmm_params;
    mmm_params.height_m = opt->height_given ? opt->height_m : file_height_m.value_or(opt->height_m);
    const models::ModelDescription human = models::buildMmm(mmm_params);
    std::optional<render::ViewRobot> robot;
    if (opt->robot == "armar3") {
      if (!opt->robot_mjcf.empty()) throw UsageError("--robot-mjcf goes with a robot given by a definition (g1, ROBOT.json), not armar3");
      models::ModelDescription armar = models::buildArmar3();
      Motion converted = converters::MmmToArmar(armar).convert(mmm);
      robot = render::ViewRobot{sim::Model::fromDescription(armar), std::move(converted), Eigen::Matrix3d::Identity()};
    } else if (!opt->robot.empty()) {
      const auto target = validate::robotByNameAndMjcf(opt->robot, opt->robot_mjcf);
      if (!target->definition) throw UsageError("--robot " + opt->robot + ": not a robot given by a definition");
      const converters::RobotRetarget retarget(target->model, target->layout, *target->definition, mmm_params.height_m);
      robot = render::ViewRobot{target->model, retarget.retarget(mmm), target->definition->R_mmm_robot()};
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

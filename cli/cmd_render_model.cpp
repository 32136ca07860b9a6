// mmmsim render-model MODEL --out PNG [--height H] [--mass M] [--width W --pixels-high H]:
// a picture of mmm, armar3 or hmc in its zero pose (headless: hidden GLFW window or EGL).
#include <fmt/format.h>

#include <cmath>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/model_files.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/render/model_picture.hpp"
#include "mmmsim/render/pose_picture.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim::cli {

void registerRenderModel(CLI::App& app) {
  struct Options {
    std::string model, out, robot_mjcf, gl = "auto";
    double height_m = kDefaultBodyHeight_m, mass_kg = 70;
    int width = 640, pixels_high = 480;
    double azimuth = -125, elevation = -12;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("render-model", "Render a picture of a model (mmm, armar3, hmc, or a robot by definition) in its zero pose");
  sub->add_option("MODEL", opt->model, "mmm, armar3, hmc, or a robot given by a definition (g1, ROBOT.json; needs --robot-mjcf)")->required();
  sub->add_option("--robot-mjcf", opt->robot_mjcf, "MODEL is a robot definition: its MJCF (G1: scene.xml); drawn at the MJCF's qpos0");
  sub->add_option("--out", opt->out, "output PNG file")->required();
  sub->add_option("--height", opt->height_m, "body height of mmm/hmc [m]")->check(CLI::Range(0.5, 2.5));
  sub->add_option("--mass", opt->mass_kg, "body mass of mmm/hmc [kg]")->check(CLI::Range(5.0, 300.0));
  sub->add_option("--width", opt->width, "image width [px]")->check(CLI::Range(16, 4096));
  sub->add_option("--pixels-high", opt->pixels_high, "image height [px]")->check(CLI::Range(16, 4096));
  sub->add_option("--azimuth", opt->azimuth, "camera azimuth [deg] (−90: from the front)");
  sub->add_option("--elevation", opt->elevation, "camera elevation [deg]");
  sub->add_option("--gl", opt->gl, "OpenGL back end: auto, glfw, egl")->check(CLI::IsMember({"auto", "glfw", "egl"}));
  addCommand(app, sub, [opt] {
    if (opt->model != "mmm" && opt->model != "armar3" && opt->model != "hmc") {
      if (!models::namesRobotDefinition(opt->model))
        throw UsageError("render-model: unknown model '" + opt->model + "' (mmm, armar3, hmc, g1, or a robot definition .json)");
      ensureNotAnInput(opt->out, {opt->model, opt->robot_mjcf});
      const auto robot = validate::robotByNameAndMjcf(opt->model, opt->robot_mjcf);
      // The same three-quarter view as for the MMM: the azimuth turned by where the robot faces
      // (MuJoCo's free camera azimuth is in the MJCF's world; the MMM faces +y).
      const auto R = robot->definition->R_mmm_robot();  // row 1: the MMM forward axis in robot coordinates
      const double robot_forward_deg = std::atan2(R(1, 1), R(1, 0)) * 180.0 / M_PI;
      render::PoseView view;
      view.qpos = Eigen::Map<const Eigen::VectorXd>(robot->model->qpos0, robot->model.nq());
      view.azimuth_deg = opt->azimuth + robot_forward_deg - 90.0;
      view.elevation_deg = opt->elevation;
      writeFileAtomically(opt->out, render::renderPosesPng(*robot->model.get(), {view}, opt->width, opt->pixels_high));
      std::cerr << fmt::format("mmmsim render-model: {} ({}×{}) → {}\n", robot->name, opt->width, opt->pixels_high, opt->out);
      return 0;
    }
    if (!opt->robot_mjcf.empty()) throw UsageError("--robot-mjcf goes with a robot given by a definition (g1, ROBOT.json)");
    // A picture needs no allowed-collision list.
    const models::ModelDescription description = models::buildModelByName(opt->model, opt->height_m, opt->mass_kg, false);
    render::PictureOptions options;
    options.width = opt->width;
    options.height = opt->pixels_high;
    options.azimuth_deg = opt->azimuth;
    options.elevation_deg = opt->elevation;
    options.backend = render::parseGlBackend(opt->gl);
    const cv::Mat picture = render::renderModelPicture(description, options);
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", picture, png)) throw std::runtime_error("cannot encode the PNG");
    writeFileAtomically(opt->out, std::string(png.begin(), png.end()));
    std::cerr << fmt::format("mmmsim render-model: {} ({}×{}) → {}\n", opt->model, opt->width, opt->pixels_high, opt->out);
    return 0;
  });
}

}  // namespace mmmsim::cli

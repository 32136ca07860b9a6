// mmmsim render-model MODEL --out PNG [--height H] [--mass M] [--width W --pixels-high H]:
// a picture of mmm, armar3 or hmc in its zero pose (headless: hidden GLFW window or EGL).
#include <fmt/format.h>

#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/model_files.hpp"
#include "mmmsim/render/model_picture.hpp"

namespace mmmsim::cli {

void registerRenderModel(CLI::App& app) {
  struct Options {
    std::string model, out, gl = "auto";
    double height_m = kDefaultBodyHeight_m, mass_kg = 70;
    int width = 640, pixels_high = 480;
    double azimuth = -125, elevation = -12;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("render-model", "Render a picture of a model (mmm, armar3, hmc) in its zero pose");
  sub->add_option("MODEL", opt->model, "mmm, armar3 or hmc")->required()->check(CLI::IsMember({"mmm", "armar3", "hmc"}));
  sub->add_option("--out", opt->out, "output PNG file")->required();
  sub->add_option("--height", opt->height_m, "body height of mmm/hmc [m]")->check(CLI::Range(0.5, 2.5));
  sub->add_option("--mass", opt->mass_kg, "body mass of mmm/hmc [kg]")->check(CLI::Range(5.0, 300.0));
  sub->add_option("--width", opt->width, "image width [px]")->check(CLI::Range(16, 4096));
  sub->add_option("--pixels-high", opt->pixels_high, "image height [px]")->check(CLI::Range(16, 4096));
  sub->add_option("--azimuth", opt->azimuth, "camera azimuth [deg] (−90: from the front)");
  sub->add_option("--elevation", opt->elevation, "camera elevation [deg]");
  sub->add_option("--gl", opt->gl, "OpenGL back end: auto, glfw, egl")->check(CLI::IsMember({"auto", "glfw", "egl"}));
  addCommand(app, sub, [opt] {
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

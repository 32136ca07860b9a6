// mmmsim models --out DIR [--height H] [--mass M] [--fovy DEG] [--samples N]: writes mmm.xml,
// armar3.xml, hmc.xml, their allowed-collision reports (<model>_collisions.txt / .json) and the
// editable ARMAR-III robot profile (armar3_profile.json). Same arguments → identical bytes.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "mmmsim/models/model_files.hpp"

namespace mmmsim::cli {

void registerModels(CLI::App& app) {
  struct Options {
    std::string out;
    double height_m = models::ModelFilesOptions{}.height_m, mass_kg = models::ModelFilesOptions{}.mass_kg,
           fovy_deg = models::ModelFilesOptions{}.fovy_deg;
    int samples = models::ModelFilesOptions{}.samples;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("models", "Write the MJCF models mmm.xml, armar3.xml, hmc.xml and their allowed-collision reports");
  sub->add_option("--out", opt->out, "output folder (created if missing)")->required();
  sub->add_option("--height", opt->height_m, "body height H of mmm and hmc [m]")->capture_default_str();
  sub->add_option("--mass", opt->mass_kg, "body mass of mmm [kg]")->capture_default_str();
  sub->add_option("--fovy", opt->fovy_deg, "vertical field of view of the ARMAR-III eye cameras [deg]")->capture_default_str();
  sub->add_option("--samples", opt->samples, "random configurations for the allowed-collision list")->capture_default_str();
  addCommand(app, sub, [opt] {
    models::ModelFilesOptions options;
    options.height_m = opt->height_m;
    options.mass_kg = opt->mass_kg;
    options.fovy_deg = opt->fovy_deg;
    options.samples = opt->samples;
    const models::ModelFilesSummary summary = models::writeModelFiles(opt->out, options);
    for (const models::ModelFileSummary& m : summary.models)
      std::cout << fmt::format("{}: {} DoF, {} bodies, {} pairs excluded, {} checked\n", m.xml.string(), m.dof, m.bodies,
                               m.excluded_pairs, m.checked_pairs);
    std::cout << summary.profile.string() << ": robot profile (edit and pass to the checker)\n";
    return 0;
  });
}

}  // namespace mmmsim::cli

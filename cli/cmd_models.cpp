// mmmsim models --out DIR [--height H] [--mass M] [--fovy DEG] [--samples N]: writes mmm.xml,
// armar3.xml, hmc.xml, their allowed-collision reports (<model>_collisions.txt / .json) and the
// editable ARMAR-III robot profile (armar3_profile.json). Same arguments → identical bytes.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/models/robot_profile.hpp"

namespace mmmsim::cli {

void registerModels(CLI::App& app) {
  struct Options {
    std::string out;
    double height_m = kDefaultBodyHeight_m, mass_kg = 70.0, fovy_deg = 48.5;
    int samples = models::AcmOptions{}.samples;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("models", "Write the MJCF models mmm.xml, armar3.xml, hmc.xml and their allowed-collision reports");
  sub->add_option("--out", opt->out, "output folder (created if missing)")->required();
  sub->add_option("--height", opt->height_m, "body height H of mmm and hmc [m]")->capture_default_str();
  sub->add_option("--mass", opt->mass_kg, "body mass of mmm [kg]")->capture_default_str();
  sub->add_option("--fovy", opt->fovy_deg, "vertical field of view of the ARMAR-III eye cameras [deg]")->capture_default_str();
  sub->add_option("--samples", opt->samples, "random configurations for the allowed-collision list")->capture_default_str();
  addCommand(app, sub, [opt] {
    if (!(opt->height_m >= 0.5 && opt->height_m <= 2.5)) throw UsageError(fmt::format("--height {} m: expected 0.5 … 2.5", opt->height_m));
    if (!(opt->mass_kg >= 10 && opt->mass_kg <= 300)) throw UsageError(fmt::format("--mass {} kg: expected 10 … 300", opt->mass_kg));
    if (!(opt->fovy_deg > 1 && opt->fovy_deg < 179)) throw UsageError(fmt::format("--fovy {}: expected 1 … 179 degrees", opt->fovy_deg));
    if (opt->samples < 0) throw UsageError("--samples must be >= 0");
    const std::filesystem::path dir(opt->out);
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (!std::filesystem::is_directory(dir)) throw UsageError("--out " + opt->out + ": cannot create the folder");

    models::AcmOptions acm;
    acm.samples = opt->samples;
    models::MmmParams mmm_params;
    mmm_params.height_m = opt->height_m;
    mmm_params.mass_kg = opt->mass_kg;
    mmm_params.allowed_collisions = false;
    models::Armar3Params armar_params;
    armar_params.fovy_deg = opt->fovy_deg;
    armar_params.allowed_collisions = false;
    models::HmcParams hmc_params;
    hmc_params.height_m = opt->height_m;
    hmc_params.mass_kg = opt->mass_kg;
    hmc_params.allowed_collisions = false;

    for (const models::ModelDescription& bare :
         {models::buildMmm(mmm_params), models::buildArmar3(armar_params), models::buildHmc(hmc_params)}) {
      models::AcmReport report;
      const models::ModelDescription model = models::withAllowedCollisions(bare, acm, &report);
      const std::filesystem::path xml = dir / (model.name() + ".xml");
      models::writeMjcfFile(xml, model);
      writeFileAtomically(dir / (model.name() + "_collisions.txt"), models::formatAcmReportText(report));
      writeFileAtomically(dir / (model.name() + "_collisions.json"), models::formatAcmReportJson(report));
      std::cout << fmt::format("{}: {} DoF, {} bodies, {} pairs excluded, {} checked\n", xml.string(), model.dof(),
                               model.bodyCount(), report.excluded.size(), report.checked.size());
    }
    writeFileAtomically(dir / "armar3_profile.json", models::armar3ProfileJson());
    std::cout << (dir / "armar3_profile.json").string() << ": robot profile (edit and pass to the checker)\n";
    return 0;
  });
}

}  // namespace mmmsim::cli

#include "mmmsim/models/model_files.hpp"

#include <fmt/format.h>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/models/robot_profile.hpp"

namespace mmmsim::models {

ModelDescription buildModelByName(const std::string& name, double height_m, double mass_kg, bool allowed_collisions) {
  if (name == "mmm") {
    MmmParams p;
    p.height_m = height_m;
    p.mass_kg = mass_kg;
    p.allowed_collisions = allowed_collisions;
    return buildMmm(p);
  }
  if (name == "armar3") {
    Armar3Params p;
    p.allowed_collisions = allowed_collisions;
    return buildArmar3(p);
  }
  if (name == "hmc") {
    HmcParams p;
    p.height_m = height_m;
    p.mass_kg = mass_kg;
    p.allowed_collisions = allowed_collisions;
    return buildHmc(p);
  }
  throw UsageError("unknown model '" + name + "' (known: mmm, armar3, hmc)");
}

LayoutPtr generatedModelLayout(const std::string& name) {
  if (name == "mmm") return mmmLayout();
  if (name == "armar3") return armar3Layout();
  if (name == "hmc") return hmcLayout();
  throw UsageError("unknown model '" + name + "' (known: mmm, armar3, hmc)");
}

std::map<std::string, std::string> generatedModelJointAliases(const std::string& name) {
  generatedModelLayout(name);  // validates the name
  return name == "armar3" ? armar3SimoxNameOfJoint() : std::map<std::string, std::string>{};
}

ModelFilesSummary writeModelFiles(const std::filesystem::path& dir, const ModelFilesOptions& o) {
  if (!(o.height_m >= 0.5 && o.height_m <= 2.5)) throw UsageError(fmt::format("--height {} m: expected 0.5 … 2.5", o.height_m));
  if (!(o.mass_kg >= 10 && o.mass_kg <= 300)) throw UsageError(fmt::format("--mass {} kg: expected 10 … 300", o.mass_kg));
  if (!(o.fovy_deg > 1 && o.fovy_deg < 179)) throw UsageError(fmt::format("--fovy {}: expected 1 … 179 degrees", o.fovy_deg));
  if (o.samples < 0) throw UsageError("--samples must be >= 0");
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (!std::filesystem::is_directory(dir)) throw UsageError("--out " + dir.string() + ": cannot create the folder");

  AcmOptions acm;
  acm.samples = o.samples;
  MmmParams mmm_params;
  mmm_params.height_m = o.height_m;
  mmm_params.mass_kg = o.mass_kg;
  mmm_params.allowed_collisions = false;
  Armar3Params armar_params;
  armar_params.fovy_deg = o.fovy_deg;
  armar_params.allowed_collisions = false;
  HmcParams hmc_params;
  hmc_params.height_m = o.height_m;
  hmc_params.mass_kg = o.mass_kg;
  hmc_params.allowed_collisions = false;

  ModelFilesSummary summary;
  for (const ModelDescription& bare : {buildMmm(mmm_params), buildArmar3(armar_params), buildHmc(hmc_params)}) {
    AcmReport report;
    const ModelDescription model = withAllowedCollisions(bare, acm, &report);
    const std::filesystem::path xml = dir / (model.name() + ".xml");
    writeMjcfFile(xml, model);
    writeFileAtomically(dir / (model.name() + "_collisions.txt"), formatAcmReportText(report));
    writeFileAtomically(dir / (model.name() + "_collisions.json"), formatAcmReportJson(report));
    summary.models.push_back({xml, model.dof(), model.bodyCount(), report.excluded.size(), report.checked.size()});
  }
  summary.profile = dir / "armar3_profile.json";
  writeFileAtomically(summary.profile, armar3ProfileJson());
  return summary;
}

}  // namespace mmmsim::models

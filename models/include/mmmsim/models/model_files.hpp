#pragma once
// The model files `mmmsim models` and the Python module's `models.write` produce: mmm.xml,
// armar3.xml, hmc.xml (MJCF with their generated allowed-collision lists), <model>_collisions.txt
// and .json (the lists' reports) and armar3_profile.json. Same options → identical bytes.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

struct ModelFilesOptions {
  double height_m = kDefaultBodyHeight_m;  ///< body height H of mmm and hmc [m], 0.5 … 2.5
  double mass_kg = 70.0;                   ///< body mass of mmm and hmc [kg], 10 … 300
  double fovy_deg = 48.5;                  ///< vertical field of view of the ARMAR-III eye cameras [deg]
  int samples = AcmOptions{}.samples;      ///< random configurations for the allowed-collision lists
};

/// What was written for one model.
struct ModelFileSummary {
  std::filesystem::path xml;
  int dof = 0, bodies = 0;
  size_t excluded_pairs = 0, checked_pairs = 0;
};

struct ModelFilesSummary {
  std::vector<ModelFileSummary> models;  ///< mmm, armar3, hmc
  std::filesystem::path profile;         ///< armar3_profile.json
};

/// "mmm", "armar3" or "hmc" built as a description (height and mass apply to mmm and hmc; the
/// allowed-collision list is sampled only when asked: it takes seconds, pictures and FK need none).
/// Throws UsageError for any other name.
ModelDescription buildModelByName(const std::string& name, double height_m, double mass_kg, bool allowed_collisions);
/// The joint layout of a generated model's trajectories (armar3Layout(), mmmLayout(), hmcLayout())
/// and its joint aliases (MJCF name → original name: ARMAR-III's Simox names; none for the others).
/// Throws UsageError for any other name.
LayoutPtr generatedModelLayout(const std::string& name);
std::map<std::string, std::string> generatedModelJointAliases(const std::string& name);

/// Writes every file into `dir` (created if missing), each atomically. Throws UsageError for
/// options outside their ranges or a folder that cannot be created.
ModelFilesSummary writeModelFiles(const std::filesystem::path& dir, const ModelFilesOptions& options = {});

}  // namespace mmmsim::models

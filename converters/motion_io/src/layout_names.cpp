#include "mmmsim/converters/layout_names.hpp"

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"

namespace mmmsim::converters {

std::vector<std::string> layoutNames() { return {"mmm", "hmc", "armar3"}; }

LayoutPtr layoutByName(const std::string& name) {
  if (name == "mmm") return mmmLayout();
  if (name == "hmc") return hmcLayout();
  if (name == "armar3") return models::armar3Layout();
  throw UsageError("unknown layout '" + name + "' (known: mmm, hmc, armar3)");
}

}  // namespace mmmsim::converters

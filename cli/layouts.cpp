#include "layouts.hpp"

#include "mmmsim/core/error.hpp"

namespace mmmsim::cli {

std::vector<std::string> layoutNames() { return {"mmm", "hmc"}; }

LayoutPtr layoutByName(const std::string& name) {
  if (name == "mmm") return mmmLayout();
  if (name == "hmc") return hmcLayout();
  throw UsageError("unknown layout '" + name + "' (known: mmm, hmc)");
}

}  // namespace mmmsim::cli

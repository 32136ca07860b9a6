#pragma once
// Joint layouts by the names the CLI accepts (--layout, --from, --to).
#include <string>
#include <vector>

#include "mmmsim/core/joint_layout.hpp"

namespace mmmsim::cli {
/// "mmm", "hmc", "armar3"; throws UsageError for any other name.
LayoutPtr layoutByName(const std::string& name);
std::vector<std::string> layoutNames();
}  // namespace mmmsim::cli

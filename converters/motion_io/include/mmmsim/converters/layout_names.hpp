#pragma once
// Joint layouts by the names the CLI and the Python module accept (--layout, --from, --to).
#include <string>
#include <vector>

#include "mmmsim/core/joint_layout.hpp"

namespace mmmsim::converters {
/// "mmm", "hmc", "armar3"; throws UsageError for any other name.
LayoutPtr layoutByName(const std::string& name);
std::vector<std::string> layoutNames();
}  // namespace mmmsim::converters

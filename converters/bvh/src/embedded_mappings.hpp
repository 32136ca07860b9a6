#pragma once
// The skeleton-mapping files of converters/bvh/mappings/, embedded at build time (so the library
// works without the source tree; the files stay the editable originals — re-run cmake after
// editing them).
#include <string>
#include <utility>
#include <vector>

namespace mmmsim::converters::detail {
/// (name, JSON text) per shipped mapping.
const std::vector<std::pair<std::string, std::string>>& embeddedBvhMappings();
}  // namespace mmmsim::converters::detail

#pragma once
// The marker-set files of markersets/, embedded at build time (embedded_markersets.cpp.in).
#include <string_view>
#include <vector>

namespace mmmsim::markerfit::detail {

struct EmbeddedMarkerSet {
  std::string_view name;
  std::string_view text;
};

const std::vector<EmbeddedMarkerSet>& embeddedMarkerSets();

}  // namespace mmmsim::markerfit::detail

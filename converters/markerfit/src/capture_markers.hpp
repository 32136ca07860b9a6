#pragma once
// The mapped markers of a capture: which C3D point each marker-set entry reads (labels matched
// exactly or after a subject prefix "Name:"), and per-frame positions in metres.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mmmsim/converters/c3d/capture.hpp"
#include "mmmsim/converters/markerfit/marker_set.hpp"

namespace mmmsim::markerfit::detail {

struct MappedMarkers {
  std::vector<MarkerMapping> markers;  ///< the entries found in the capture
  std::vector<int> points;             ///< C3D point index per entry
  std::vector<std::string> unmapped;   ///< entries not in the capture
};

MappedMarkers mapMarkers(const c3d::Capture& capture, const MarkerSet& set);

/// Positions [m] of the mapped markers in frame `frame_index` into targets_m (3 × n) and
/// visible (n); returns the count seen.
int framePositions(const c3d::Capture& capture, const MappedMarkers& mapped, long frame_index, Eigen::Matrix3Xd& targets_m,
                   std::vector<char>& visible);

}  // namespace mmmsim::markerfit::detail

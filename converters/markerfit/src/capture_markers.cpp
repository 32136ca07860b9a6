#include "capture_markers.hpp"

#include <cmath>

namespace mmmsim::markerfit::detail {

MappedMarkers mapMarkers(const c3d::Capture& capture, const MarkerSet& set) {
  MappedMarkers out;
  for (const MarkerMapping& m : set.markers) {
    int found = capture.pointIndex(m.label);
    if (found < 0) {
      for (int p = 0; p < capture.pointCount(); ++p) {
        const std::string& l = capture.labels[static_cast<size_t>(p)];
        const auto colon = l.rfind(':');
        if (colon != std::string::npos && l.compare(colon + 1, std::string::npos, m.label) == 0) {
          found = p;
          break;
        }
      }
    }
    if (found < 0) {
      out.unmapped.push_back(m.label);
      continue;
    }
    out.markers.push_back(m);
    out.points.push_back(found);
  }
  return out;
}

int framePositions(const c3d::Capture& capture, const MappedMarkers& mapped, long frame_index, Eigen::Matrix3Xd& targets_m,
                   std::vector<char>& visible) {
  const int n = static_cast<int>(mapped.points.size());
  targets_m.resize(3, n);
  visible.assign(static_cast<size_t>(n), 0);
  int seen = 0;
  for (int k = 0; k < n; ++k) {
    const c3d::PointSample& s = capture.sample(frame_index, mapped.points[static_cast<size_t>(k)]);
    const Eigen::Vector3d p_m = s.p_lab_mm.cast<double>() * 1e-3;
    if (!s.seen() || !p_m.allFinite()) {
      targets_m.col(k).setZero();
      continue;
    }
    targets_m.col(k) = p_m;
    visible[static_cast<size_t>(k)] = 1;
    ++seen;
  }
  return seen;
}

}  // namespace mmmsim::markerfit::detail

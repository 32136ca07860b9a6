// Convex hull and inside distance of a support polygon (see support_polygon.hpp).
#include "support_polygon.hpp"

#include <algorithm>
#include <limits>

#include "mmmsim/core/convex_polygon.hpp"

namespace mmmsim::converters::robot_retarget_detail {
double SupportPolygon::insideDistance(const Eigen::Vector2d& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < normals.size(); ++e) d = std::min(d, offsets[e] - normals[e].dot(p));
  return normals.empty() ? -(p - vertices[0]).norm() : d;
}

SupportPolygon supportPolygon(const std::vector<Eigen::Vector2d>& points) {
  SupportPolygon poly;
  for (int i : convexHull(points)) poly.vertices.push_back(points[static_cast<size_t>(i)]);  // core's hull
  if (poly.vertices.size() < 2) return poly;
  for (size_t i = 0; i < poly.vertices.size(); ++i) {
    const Eigen::Vector2d e = poly.vertices[(i + 1) % poly.vertices.size()] - poly.vertices[i];
    if (e.norm() < 1e-12) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward for counter-clockwise
    poly.normals.push_back(n);
    poly.offsets.push_back(n.dot(poly.vertices[i]));
  }
  return poly;
}

}  // namespace mmmsim::converters::robot_retarget_detail

// Convex hull and inside distance of a support polygon (see support_polygon.hpp).
#include "support_polygon.hpp"

#include <algorithm>
#include <limits>

namespace mmmsim::converters::robot_retarget_detail {
namespace {

double cross(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

}  // namespace

double SupportPolygon::insideDistance(const Eigen::Vector2d& p) const {
  if (empty()) return std::numeric_limits<double>::infinity();
  double d = std::numeric_limits<double>::infinity();
  for (size_t e = 0; e < normals.size(); ++e) d = std::min(d, offsets[e] - normals[e].dot(p));
  return normals.empty() ? -(p - vertices[0]).norm() : d;
}

SupportPolygon convexHull(std::vector<Eigen::Vector2d> points) {
  SupportPolygon poly;
  if (points.empty()) return poly;
  std::sort(points.begin(), points.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
  });
  std::vector<Eigen::Vector2d> hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {  // lower hull
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, t = k + 1; i-- > 0;) {  // upper hull
    while (k >= t && cross(hull[k - 2], hull[k - 1], points[i]) <= 0) --k;
    hull[k++] = points[i];
  }
  hull.resize(k > 1 ? k - 1 : k);
  poly.vertices = hull;
  if (hull.size() < 2) return poly;
  for (size_t i = 0; i < hull.size(); ++i) {
    const Eigen::Vector2d e = hull[(i + 1) % hull.size()] - hull[i];
    if (e.norm() < 1e-12) continue;
    const Eigen::Vector2d n = Eigen::Vector2d(e.y(), -e.x()).normalized();  // outward for counter-clockwise
    poly.normals.push_back(n);
    poly.offsets.push_back(n.dot(hull[i]));
  }
  return poly;
}

}  // namespace mmmsim::converters::robot_retarget_detail

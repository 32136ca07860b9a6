// Convex hulls and signed distances in the plane (see convex_polygon.hpp).
#include "mmmsim/core/convex_polygon.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace mmmsim {
namespace {

using Eigen::Vector2d;

double cross(const Vector2d& o, const Vector2d& a, const Vector2d& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); }

double distanceToSegment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

std::vector<int> convexHull(const std::vector<Vector2d>& p) {
  std::vector<int> idx(p.size());
  std::iota(idx.begin(), idx.end(), 0);
  std::sort(idx.begin(), idx.end(), [&](int a, int b) { return p[a].x() < p[b].x() || (p[a].x() == p[b].x() && p[a].y() < p[b].y()); });
  idx.erase(std::unique(idx.begin(), idx.end(), [&](int a, int b) { return (p[a] - p[b]).norm() < 1e-12; }), idx.end());
  if (idx.size() < 3) return idx;
  std::vector<int> hull(2 * idx.size());
  size_t k = 0;
  for (int i : idx) {  // lower chain
    while (k >= 2 && cross(p[hull[k - 2]], p[hull[k - 1]], p[i]) <= 0) --k;
    hull[k++] = i;
  }
  for (size_t i = idx.size() - 1, lower = k + 1; i-- > 0;) {  // upper chain
    while (k >= lower && cross(p[hull[k - 2]], p[hull[k - 1]], p[idx[i]]) <= 0) --k;
    hull[k++] = idx[i];
  }
  hull.resize(k - 1);  // the last point is the first
  return hull;
}

double signedDistanceInside(const std::vector<Vector2d>& poly, const Vector2d& p) {
  if (poly.empty()) return NAN;
  if (poly.size() == 1) return -(p - poly[0]).norm();
  if (poly.size() == 2) return -distanceToSegment(p, poly[0], poly[1]);
  double nearest = INFINITY;
  bool inside = true;
  for (size_t i = 0; i < poly.size(); ++i) {
    const Vector2d& a = poly[i];
    const Vector2d& b = poly[(i + 1) % poly.size()];
    nearest = std::min(nearest, distanceToSegment(p, a, b));
    if (cross(a, b, p) < 0) inside = false;  // right of a counter-clockwise edge
  }
  return inside ? nearest : -nearest;
}

}  // namespace mmmsim

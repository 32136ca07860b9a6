#include "mmmsim/validate/support_polygon.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>
#include <string>

namespace mmmsim::validate {
namespace {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector2d;
using Eigen::Vector3d;
using RowMat = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

double cross(const Vector2d& o, const Vector2d& a, const Vector2d& b) { return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x(); }

double distanceToSegment(const Vector2d& p, const Vector2d& a, const Vector2d& b) {
  const Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double s = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + s * ab)).norm();
}

}  // namespace

void footprintCandidates_world_m(const mjModel& m, const mjData& d, int g, int floor, std::vector<Vector3d>& out) {
  const Vector3d n = Map<const RowMat>(d.geom_xmat + 9 * floor).col(2);  // the floor's normal
  const Vector3d c = Map<const Vector3d>(d.geom_xpos + 3 * g);
  const Matrix3d R_world_geom = Map<const RowMat>(d.geom_xmat + 9 * g);
  const double* s = m.geom_size + 3 * g;
  const Vector3d axis = R_world_geom.col(2);
  switch (m.geom_type[g]) {
    case mjGEOM_SPHERE: out.push_back(c - s[0] * n); return;
    case mjGEOM_CAPSULE:
      for (double side : {-1.0, 1.0}) out.push_back(c + side * s[1] * axis - s[0] * n);
      return;
    case mjGEOM_BOX:
      for (int corner = 0; corner < 8; ++corner) {
        const Vector3d local((corner & 1 ? 1 : -1) * s[0], (corner & 2 ? 1 : -1) * s[1], (corner & 4 ? 1 : -1) * s[2]);
        out.push_back(c + R_world_geom * local);
      }
      return;
    case mjGEOM_CYLINDER:
      for (double side : {-1.0, 1.0}) {
        const Vector3d cap = c + side * s[1] * axis;
        for (int i = 0; i < 8; ++i) {
          const double a = i * M_PI / 4;
          out.push_back(cap + s[0] * (std::cos(a) * R_world_geom.col(0) + std::sin(a) * R_world_geom.col(1)));
        }
        const Vector3d down = -(n - n.dot(axis) * axis);  // in the cap's plane, away from the normal
        if (down.norm() > 1e-9) out.push_back(cap + s[0] * down.normalized());
      }
      return;
    case mjGEOM_ELLIPSOID: {
      const Vector3d a = R_world_geom.transpose() * n;  // the normal in the geom's frame
      const Vector3d S = Map<const Vector3d>(s);
      const Vector3d Sa = S.cwiseProduct(a);
      out.push_back(c - R_world_geom * (S.cwiseProduct(Sa) / std::max(Sa.norm(), 1e-300)));
      return;
    }
    case mjGEOM_MESH: {
      const int mesh = m.geom_dataid[g];
      const float* v = m.mesh_vert + 3 * m.mesh_vertadr[mesh];  // in the geom's frame
      for (int i = 0; i < m.mesh_vertnum[mesh]; ++i) out.push_back(c + R_world_geom * Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]));
      return;
    }
    default: throw std::invalid_argument("geom " + std::to_string(g) + " is a plane or height field on a moving body: no footprint");
  }
}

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

}  // namespace mmmsim::validate

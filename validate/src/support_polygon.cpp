#include "mmmsim/validate/support_polygon.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mmmsim::validate {
namespace {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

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



}  // namespace mmmsim::validate

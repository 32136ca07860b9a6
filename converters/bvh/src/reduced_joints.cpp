#include "reduced_joints.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mmmsim/converters/kit_root_rotation.hpp"
#include "mmmsim/core/rotation.hpp"

namespace mmmsim::converters::detail {
namespace {
using Eigen::Matrix3d;
using Eigen::Vector3d;
using MmmSegment = detail::MmmSegment;

// `angle` moved by whole turns to within π of `hint`.
double near(double angle, double hint) { return hint + wrapAngle(angle - hint); }

}  // namespace

Vector3d projectRotation(const Matrix3d& R, const MmmSegment& s, const Vector3d& hint) {
  const auto& free = s.free;
  if (free[0] && free[1] && free[2]) return nearestEulerAngles(kXZY, R, hint);
  const Vector3d& m = s.direction;
  const Vector3d d = R * m;
  const bool along_z = std::abs(m.z()) > 0.999;
  if (free[0] && !free[1] && !free[2]) {  // knee: the turn about x that brings m closest to d
    const double cross = m.y() * d.z() - m.z() * d.y(), dot = m.y() * d.y() + m.z() * d.z();
    const double alpha = std::hypot(cross, dot) < 1e-12 ? hint[0] : near(std::atan2(cross, dot), hint[0]);
    return {alpha, 0.0, 0.0};
  }
  if (along_z && free[0] && free[1] && !free[2]) {  // elbow: flexion from the direction, then the twist about z
    const double cross = m.y() * d.z() - m.z() * d.y(), dot = m.y() * d.y() + m.z() * d.z();
    const double alpha = std::hypot(cross, dot) < 1e-12 ? hint[0] : near(std::atan2(cross, dot), hint[0]);
    const Matrix3d T = Rx(alpha).transpose() * R;
    const double beta = near(std::atan2(T(1, 0) - T(0, 1), T(0, 0) + T(1, 1)), hint[1]);
    return {alpha, beta, 0.0};
  }
  if (along_z && free[0] && !free[1] && free[2]) {  // wrist: both angles from the direction
    const double sign = m.z() > 0 ? 1.0 : -1.0;
    const double gamma = near(std::asin(std::clamp(sign * d.x(), -1.0, 1.0)), hint[2]);
    const double alpha = std::cos(gamma) < 1e-9 ? hint[0] : near(std::atan2(-sign * d.y(), sign * d.z()), hint[0]);
    return {alpha, 0.0, gamma};
  }
  Vector3d q = nearestEulerAngles(kXZY, R, hint);  // any other reduced joint: drop what is fixed
  for (int k = 0; k < 3; ++k)
    if (!free[k]) q[k] = 0.0;
  return q;
}

Matrix3d minimalRotation(const Vector3d& from, const Vector3d& to) {
  return Eigen::Quaterniond::FromTwoVectors(from, to).toRotationMatrix();
}

Matrix3d twistToHingePlane(const Matrix3d& M, const Vector3d& m, const Vector3d& f) {
  const Vector3d u = M * m;
  const Vector3d n = u.cross(f);
  const double bend = std::atan2(n.norm(), u.dot(f));
  const double w = std::clamp((bend - 3.0 * M_PI / 180) / (7.0 * M_PI / 180), 0.0, 1.0);
  if (w <= 0) return M;
  const Vector3d x = M.col(0), axis = n.normalized();
  double phi = std::atan2(u.dot(x.cross(axis)), x.dot(axis));  // turn about u taking x to +n
  if (std::abs(phi) > M_PI / 2) phi = wrapAngle(phi + M_PI);   // or to −n, whichever is nearer
  return Eigen::AngleAxisd(w * phi, u).toRotationMatrix() * M;
}

}  // namespace mmmsim::converters::detail

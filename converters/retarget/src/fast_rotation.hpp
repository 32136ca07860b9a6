#pragma once
// Inline rotation kernels for the per-frame hot paths (f2 at ≥ 10⁶ frames/s): closed-form
// X'Z'Y' composition with one sincos per angle, and Rodrigues from a known (cos, sin).
// They compute exactly what core's composeEuler / an angle-axis rotation compute (tested
// against them); core stays the reference implementation.
#include <Eigen/Core>
#include <cmath>

namespace mmmsim::converters::detail {

/// R_X'Z'Y'(a, b, c) = Rx(a)·Rz(b)·Ry(c), written out.
inline Eigen::Matrix3d composeXZY(double a, double b, double c) {
  double sa, ca, sb, cb, sc, cc;
  ::sincos(a, &sa, &ca);
  ::sincos(b, &sb, &cb);
  ::sincos(c, &sc, &cc);
  Eigen::Matrix3d R;
  R(0, 0) = cb * cc;
  R(0, 1) = -sb;
  R(0, 2) = cb * sc;
  R(1, 0) = ca * sb * cc + sa * sc;
  R(1, 1) = ca * cb;
  R(1, 2) = ca * sb * sc - sa * cc;
  R(2, 0) = sa * sb * cc - ca * sc;
  R(2, 1) = sa * cb;
  R(2, 2) = sa * sb * sc + ca * cc;
  return R;
}
inline Eigen::Matrix3d composeXZY(const double* q) { return composeXZY(q[0], q[1], q[2]); }

/// Rotation about the unit axis k with the given cosine and sine of the angle.
inline Eigen::Matrix3d rodrigues(const Eigen::Vector3d& k, double c, double s) {
  const double t = 1.0 - c;
  Eigen::Matrix3d R;
  R << c + t * k.x() * k.x(), t * k.x() * k.y() - s * k.z(), t * k.x() * k.z() + s * k.y(),
      t * k.x() * k.y() + s * k.z(), c + t * k.y() * k.y(), t * k.y() * k.z() - s * k.x(),
      t * k.x() * k.z() - s * k.y(), t * k.y() * k.z() + s * k.x(), c + t * k.z() * k.z();
  return R;
}

/// Rotation about world z by ψ given cos ψ and sin ψ.
inline Eigen::Matrix3d rotZ(double c, double s) {
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

}  // namespace mmmsim::converters::detail

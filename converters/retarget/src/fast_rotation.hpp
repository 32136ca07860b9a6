#pragma once
// Inline rotation kernels for the per-frame hot path of f2 (≥ 10⁶ frames/s): rotations built
// from sines and cosines that were computed in one batch (vector_math.hpp). They compute what
// core's composeEuler computes; core stays the reference implementation.
#include <Eigen/Core>
#include <cmath>

namespace mmmsim::converters::detail {

/// R_X'Z'Y' = Rx(a)·Rz(b)·Ry(c) from the sines s = (sin a, sin b, sin c) and cosines c, written out.
inline Eigen::Matrix3d composeXZY(const double* s, const double* c) {
  const double sa = s[0], sb = s[1], sc = s[2], ca = c[0], cb = c[1], cc = c[2];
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

/// Rotation about world z by ψ given cos ψ and sin ψ.
inline Eigen::Matrix3d rotZ(double c, double s) {
  Eigen::Matrix3d R;
  R << c, -s, 0, s, c, 0, 0, 0, 1;
  return R;
}

}  // namespace mmmsim::converters::detail

#pragma once
// Rotations on Eigen: elementary rotations, the 12 intrinsic Euler / Tait-Bryan sequences,
// composition and decomposition with both solutions, and angle wrapping. Angles in radians.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <optional>
#include <string>
#include <string_view>

namespace mmmsim {

enum class Axis : int { X = 0, Y = 1, Z = 2 };

/// Rotation about a principal axis by `angle_rad`.
Eigen::Matrix3d axisRotation(Axis axis, double angle_rad);
inline Eigen::Matrix3d Rx(double a) { return axisRotation(Axis::X, a); }
inline Eigen::Matrix3d Ry(double a) { return axisRotation(Axis::Y, a); }
inline Eigen::Matrix3d Rz(double a) { return axisRotation(Axis::Z, a); }

/// An intrinsic rotation sequence: first about axis[0], then about the new axis[1], then the
/// newest axis[2]; R = R_axis0(α)·R_axis1(β)·R_axis2(γ). Tait-Bryan when all three differ,
/// proper Euler when axis[0] == axis[2].
struct EulerSequence {
  std::array<Axis, 3> axis;

  bool isTaitBryan() const { return axis[0] != axis[2]; }
  /// "XZY" style name (read as X'Z'Y').
  std::string name() const;
  /// Parses "XZY", "xzy", "X'Z'Y'", "ZYX" ...; nullopt for anything else.
  static std::optional<EulerSequence> parse(std::string_view text);
  /// All 12 valid sequences.
  static const std::array<EulerSequence, 12>& all();
  bool operator==(const EulerSequence&) const = default;
};

/// The MMM's convention (Table I of the seed): R_X'Z'Y'(α, β, γ) = Rx(α)·Rz(β)·Ry(γ).
inline constexpr EulerSequence kXZY{{Axis::X, Axis::Z, Axis::Y}};
/// ARMAR-III's shoulder convention in the seed: R_Z'X'Y'.
inline constexpr EulerSequence kZXY{{Axis::Z, Axis::X, Axis::Y}};

Eigen::Matrix3d composeEuler(const EulerSequence& seq, const Eigen::Vector3d& angles_rad);

/// R_X'Z'Y'(a, b, c) = Rx(a)·Rz(b)·Ry(c) written out from sines sin_abc = (sin a, sin b, sin c)
/// and cosines cos_abc computed beforehand (f2 computes them for all segments in one batch,
/// converters' vector_math.hpp): the fast path for per-frame hot loops. Equal to
/// composeEuler(kXZY, (a, b, c)) up to rounding; composeEuler stays the reference.
inline Eigen::Matrix3d composeXZY(const double* sin_abc, const double* cos_abc) {
  const double sa = sin_abc[0], sb = sin_abc[1], sc = sin_abc[2], ca = cos_abc[0], cb = cos_abc[1], cc = cos_abc[2];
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

/// The same from the angles (rad): std::sin / std::cos of each, then the written-out product.
inline Eigen::Matrix3d composeXZY(double a_rad, double b_rad, double c_rad) {
  const double s[3] = {std::sin(a_rad), std::sin(b_rad), std::sin(c_rad)};
  const double c[3] = {std::cos(a_rad), std::cos(b_rad), std::cos(c_rad)};
  return composeXZY(s, c);
}

/// Rz(ψ) from cos ψ and sin ψ computed beforehand.
inline Eigen::Matrix3d RzFromCosSin(double cos_psi, double sin_psi) {
  Eigen::Matrix3d R;
  R << cos_psi, -sin_psi, 0, sin_psi, cos_psi, 0, 0, 0, 1;
  return R;
}

/// Both angle triples that recompose to R, each wrapped to (−π, π].
/// solution[0] has the middle angle in [−π/2, π/2] (Tait-Bryan) or [0, π] (proper Euler);
/// solution[1] is the other branch. At gimbal lock (middle axis aligned with the first and
/// last, |cos β| < 1e-14 for Tait-Bryan, |sin β| < 1e-14 for proper Euler) the first angle is defined as 0 in both and the
/// whole remaining rotation goes to the last angle; `gimbal_lock` is then true.
struct EulerSolutions {
  std::array<Eigen::Vector3d, 2> solution;
  bool gimbal_lock = false;
};
EulerSolutions decomposeEuler(const EulerSequence& seq, const Eigen::Matrix3d& R);

/// Wraps an angle to (−π, π].
double wrapAngle(double angle_rad);
/// Angle of the rotation R_a^T·R_b in radians, in [0, π] (geodesic distance on SO(3)).
double rotationDistance(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b);

}  // namespace mmmsim

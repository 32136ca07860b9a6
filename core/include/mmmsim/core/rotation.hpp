#pragma once
// Rotations on Eigen: elementary rotations, the 12 intrinsic Euler / Tait-Bryan sequences,
// composition and decomposition with both solutions, and angle wrapping. Angles in radians.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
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

#pragma once
// Inverse kinematics of an orientation chain of three intersecting revolute axes (a "spherical
// wrist" in robotics terms): shoulders, wrist pairs, hips and necks of humans and humanoids.
//
//   R(q) = A · Rot(a1, q1) · B · Rot(a2, q2) · C · Rot(a3, q3) · D
//
// A, B, C, D are fixed rotations (before, between and after the axes); a1, a2, a3 are unit axes,
// each in the frame of its own joint. Given R, `solve` returns both angle triples (q1, q2, q3)
// in radians, wrapped to (−π, π]. Everything is fixed-size Eigen; `solve` does not allocate.
#include <Eigen/Core>
#include <array>

namespace mmmsim::converters {

struct ThreeAxisSolutions {
  /// q[0] has the "+" branch (see ThreeAxisChain::solve), q[1] the other one.
  std::array<Eigen::Vector3d, 2> q;
  /// The first and last axis are aligned at this target (gimbal lock): q1 is then defined as 0
  /// in both solutions, the whole rotation about the common axis goes to q3, and q[0] == q[1].
  bool singular = false;
  /// False when no angles reproduce the target (possible only if the axes cannot reach every
  /// rotation, e.g. a2 not perpendicular to a1 and a3). Then q holds angles that bring the third
  /// axis near its target direction (the cones' closest approach) and `residual_rad` says how far
  /// the result is from the target (geodesic angle). True for every target when a1 ⊥ a2 ⊥ a3
  /// (consecutive axes perpendicular), as in all chains mmmsim uses.
  bool exact = true;
  double residual_rad = 0;
};

/// Both solutions before their arc tangents: q[b][k] = atan2(s[b][k], c[b][k]). Hot paths collect
/// these from several chains and take all the arc tangents in one batch (vector_math.hpp).
struct ThreeAxisSinCos {
  double s[2][3], c[2][3];
  bool singular = false;
  bool exact = true;
};

class ThreeAxisChain {
 public:
  /// Throws std::invalid_argument when an axis is not a unit vector (|‖a‖ − 1| > 1e-9; axes are
  /// normalised) or when consecutive axes are parallel (the chain would lose a DoF everywhere).
  ThreeAxisChain(const Eigen::Matrix3d& before, const Eigen::Vector3d& axis1, const Eigen::Matrix3d& between12,
                 const Eigen::Vector3d& axis2, const Eigen::Matrix3d& between23, const Eigen::Vector3d& axis3,
                 const Eigen::Matrix3d& after);
  /// The X'Z'Y' chain x, z, y without fixed rotations (a placeholder until assigned).
  ThreeAxisChain();
  /// Convenience: no fixed rotations between the axes.
  static ThreeAxisChain simple(const Eigen::Vector3d& axis1, const Eigen::Vector3d& axis2, const Eigen::Vector3d& axis3,
                               const Eigen::Matrix3d& before = Eigen::Matrix3d::Identity(),
                               const Eigen::Matrix3d& after = Eigen::Matrix3d::Identity());

  /// Forward: R(q).
  Eigen::Matrix3d compose(const Eigen::Vector3d& q) const;

  /// Inverse: both q with R(q) = R_target.
  ///
  /// Method (Paden–Kahan subproblem 2 on the reduced chain Rot(v1,q1)·Rot(v2,q2)·Rot(v3,q3) = M):
  /// the third axis v3 must be carried onto M·v3 by the first two rotations. The intermediate
  /// direction c = Rot(v2,q2)·v3 = Rot(v1,−q1)·M·v3 lies on two cones (about v1 and about v2);
  /// c = a·v1 + b·v2 ± g·n with n = v1×v2/|v1×v2|, the sign of g gives the two branches
  /// (q[0]: +g). q2 and q1 follow as single-axis rotations (subproblem 1), q3 from the rest,
  /// M' = (Rot(v1,q1)·Rot(v2,q2))ᵀ·M, so that the recomposition is exact to rounding even next
  /// to the singularity.
  ThreeAxisSolutions solve(const Eigen::Matrix3d& R_target) const;

  /// solve() in two steps: the (sin, cos) of every angle, then the angles from their arc
  /// tangents (`q[3·branch + k]` = atan2 of pair k of that branch) wrapped to (−π, π].
  ThreeAxisSinCos solveSinCos(const Eigen::Matrix3d& R_target) const;
  ThreeAxisSolutions fromAngles(const ThreeAxisSinCos& sc, const double* q, const Eigen::Matrix3d& R_target) const;

  /// The reduced axes v1, v2, v3 (all in the frame after A) and the fixed rotations.
  const Eigen::Vector3d& reducedAxis(int i) const { return v_[i]; }

 private:
  Eigen::Matrix3d before_, between12_, between23_, after_;
  Eigen::Vector3d axis_[3];
  // Reduction: M = Aᵀ·R·E with E = (B·C·D)ᵀ; v1 = a1, v2 = B·a2, v3 = B·C·a3.
  Eigen::Matrix3d A_T_, E_;
  Eigen::Vector3d v_[3];
  Eigen::Vector3d n_;  // v1 × v2, normalised
  double d12_ = 0, s12_ = 1;  // v1·v2 and 1 − (v1·v2)²
  Eigen::Vector3d w_;         // v2 − (v1·v2)·v1
  std::array<double, 4> k_{};  // q2 subproblem in the plane ⊥ v2 (see solve)
  double mirror_c2_ = 1, mirror_s2_ = 0;  // cos and sin of 2φ_U (the q2 branches' mirror)
  Eigen::Vector3d x3_;  // a unit vector ⊥ v3: q3 is the angle that turns it onto its target
};

/// Rotation by `angle_rad` about the unit axis `axis` (Rodrigues).
Eigen::Matrix3d axisAngleRotation(const Eigen::Vector3d& axis, double angle_rad);

/// Angle θ that best writes N as a rotation about the unit axis `axis`: from the part of N
/// perpendicular to the axis (exact when N is such a rotation), in (−π, π].
double angleAboutAxis(const Eigen::Vector3d& axis, const Eigen::Matrix3d& N);

}  // namespace mmmsim::converters

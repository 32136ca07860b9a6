#include "mmmsim/converters/three_axis_solver.hpp"

#include <cmath>
#include <stdexcept>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::converters {
namespace {

// Below this |v1 × M·v3| the first and last axes are taken as aligned (gimbal lock): q1 cannot be
// observed and is set to 0. Keeping it tiny costs nothing: q3 absorbs the rest exactly.
constexpr double kSingular = 1e-14;

Eigen::Vector3d unitAxis(const Eigen::Vector3d& a, const char* which) {
  const double n = a.norm();
  if (!(std::abs(n - 1.0) <= 1e-9)) throw std::invalid_argument(std::string("ThreeAxisChain: ") + which + " is not a unit vector");
  return a / n;
}

// Angle that rotates `from` onto `to` about the unit axis (Paden–Kahan subproblem 1), from their
// components perpendicular to the axis. Taking the perpendicular parts first (rather than
// from·to − (a·from)(a·to)) keeps the angle accurate when both lie close to the axis.
// The angle is kept as its (cos, sin): the rotation is rebuilt from them, and the arc tangent
// is taken later (solve, or batched over several chains by the caller).
struct Angle {
  double c, s;
};
Angle unitSinCos(double s, double c) {
  const double h = std::sqrt(s * s + c * c);  // no overflow risk for unit-scale vectors; hypot is 3× slower
  if (!(h > 0)) return {1.0, 0.0};
  return {c / h, s / h};
}

Eigen::Vector3d perpendicularPart(const Eigen::Vector3d& axis, const Eigen::Vector3d& v) { return v - axis.dot(v) * axis; }

// Rodrigues on a vector: the rotation about the unit axis k with cosine c and sine s, applied to v.
inline __attribute__((always_inline)) Eigen::Vector3d rotateVector(const Eigen::Vector3d& k, double c, double s, const Eigen::Vector3d& v) {
  return c * v + s * k.cross(v) + ((1.0 - c) * k.dot(v)) * k;
}

}  // namespace

Eigen::Matrix3d axisAngleRotation(const Eigen::Vector3d& k, double angle) {
  const double c = std::cos(angle), s = std::sin(angle), t = 1.0 - c;
  Eigen::Matrix3d R;
  R << c + t * k.x() * k.x(), t * k.x() * k.y() - s * k.z(), t * k.x() * k.z() + s * k.y(),
      t * k.x() * k.y() + s * k.z(), c + t * k.y() * k.y(), t * k.y() * k.z() - s * k.x(),
      t * k.x() * k.z() - s * k.y(), t * k.y() * k.z() + s * k.x(), c + t * k.z() * k.z();
  return R;
}

double angleAboutAxis(const Eigen::Vector3d& k, const Eigen::Matrix3d& N) {
  // N = cI + s[k]× + (1 − c)kkᵀ  ⇒  tr N − kᵀNk = 2c,  vee(N − Nᵀ) = 2s·k.
  const Eigen::Vector3d vee(N(2, 1) - N(1, 2), N(0, 2) - N(2, 0), N(1, 0) - N(0, 1));
  const double s2 = k.dot(vee);
  const double c2 = N.trace() - k.dot(N * k);
  const double q = std::atan2(s2, c2);  // in [−π, π]
  return q == -M_PI ? M_PI : q;
}

ThreeAxisChain::ThreeAxisChain(const Eigen::Matrix3d& before, const Eigen::Vector3d& axis1, const Eigen::Matrix3d& between12,
                               const Eigen::Vector3d& axis2, const Eigen::Matrix3d& between23, const Eigen::Vector3d& axis3,
                               const Eigen::Matrix3d& after)
    : before_(before), between12_(between12), between23_(between23), after_(after) {
  axis_[0] = unitAxis(axis1, "axis 1");
  axis_[1] = unitAxis(axis2, "axis 2");
  axis_[2] = unitAxis(axis3, "axis 3");
  A_T_ = before_.transpose();
  E_ = (between12_ * between23_ * after_).transpose();
  v_[0] = axis_[0];
  v_[1] = between12_ * axis_[1];
  v_[2] = between12_ * between23_ * axis_[2];
  const Eigen::Vector3d n = v_[0].cross(v_[1]);
  if (n.norm() < 1e-9) throw std::invalid_argument("ThreeAxisChain: axes 1 and 2 are parallel");
  if (v_[1].cross(v_[2]).norm() < 1e-9) throw std::invalid_argument("ThreeAxisChain: axes 2 and 3 are parallel");
  n_ = n.normalized();
  d12_ = v_[0].dot(v_[1]);
  s12_ = 1.0 - d12_ * d12_;
  // Constants of the q2 and q1 subproblems (see solve).
  const Eigen::Vector3d u = v_[0] - d12_ * v_[1];
  w_ = v_[1] - d12_ * v_[0];
  const Eigen::Vector3d p_perp2 = perpendicularPart(v_[1], v_[2]);
  k_ = {v_[1].dot(p_perp2.cross(u)), v_[1].dot(p_perp2.cross(n_)), p_perp2.dot(u), p_perp2.dot(n_)};
  const double two_phi_u = 2.0 * std::atan2(k_[0], k_[2]);
  mirror_c2_ = std::cos(two_phi_u);
  mirror_s2_ = std::sin(two_phi_u);
  // Any unit vector ⊥ v3; take the cross product with the world axis least aligned with v3.
  Eigen::Index least = 0;
  v_[2].cwiseAbs().minCoeff(&least);
  x3_ = v_[2].cross(Eigen::Vector3d::Unit(least)).normalized();
}

ThreeAxisChain::ThreeAxisChain()
    : ThreeAxisChain(Eigen::Matrix3d::Identity(), Eigen::Vector3d::UnitX(), Eigen::Matrix3d::Identity(), Eigen::Vector3d::UnitZ(),
                     Eigen::Matrix3d::Identity(), Eigen::Vector3d::UnitY(), Eigen::Matrix3d::Identity()) {}

ThreeAxisChain ThreeAxisChain::simple(const Eigen::Vector3d& a1, const Eigen::Vector3d& a2, const Eigen::Vector3d& a3,
                                      const Eigen::Matrix3d& before, const Eigen::Matrix3d& after) {
  const Eigen::Matrix3d I = Eigen::Matrix3d::Identity();
  return ThreeAxisChain(before, a1, I, a2, I, a3, after);
}

Eigen::Matrix3d ThreeAxisChain::compose(const Eigen::Vector3d& q) const {
  return before_ * axisAngleRotation(axis_[0], q[0]) * between12_ * axisAngleRotation(axis_[1], q[1]) * between23_ *
         axisAngleRotation(axis_[2], q[2]) * after_;
}

ThreeAxisSolutions ThreeAxisChain::solve(const Eigen::Matrix3d& R_target) const {
  const ThreeAxisSinCos sc = solveSinCos(R_target);
  double q[6];
  for (int b = 0; b < 2; ++b)
    for (int k = 0; k < 3; ++k) q[3 * b + k] = std::atan2(sc.s[b][k], sc.c[b][k]);
  return fromAngles(sc, q, R_target);
}

ThreeAxisSolutions ThreeAxisChain::fromAngles(const ThreeAxisSinCos& sc, const double* q, const Eigen::Matrix3d& R_target) const {
  ThreeAxisSolutions out;
  out.singular = sc.singular;
  out.exact = sc.exact;
  for (int b = 0; b < 2; ++b)
    for (int k = 0; k < 3; ++k) out.q[b][k] = q[3 * b + k] == -M_PI ? M_PI : q[3 * b + k];  // atan2 is in [−π, π]
  if (!out.exact) out.residual_rad = rotationDistance(compose(out.q[0]), R_target);
  return out;
}

ThreeAxisSinCos ThreeAxisChain::solveSinCos(const Eigen::Matrix3d& R_target) const {
  const Eigen::Vector3d& v1 = v_[0];
  const Eigen::Vector3d& v2 = v_[1];
  const Eigen::Vector3d& v3 = v_[2];
  const Eigen::Matrix3d M = A_T_ * R_target * E_;
  const Eigen::Vector3d p = v3;       // the third axis is fixed by its own rotation ...
  const Eigen::Vector3d q = M * v3;   // ... so the first two must carry it here.

  // c = a·v1 + b·v2 + g·n with v1·c = v1·q and v2·c = v2·p (rotations keep axial components).
  const double v1q = v1.dot(q), v2p = v2.dot(p);
  const double a = (v1q - d12_ * v2p) / s12_;
  const double b = (v2p - d12_ * v1q) / s12_;
  // |c|² = 1 fixes g. Of the equivalent forms g² = |v1×q|² − b²(1−d²) = |v2×p|² − a²(1−d²),
  // take the one that subtracts less (least cancellation); with v2 ⊥ v3 (b = 0) it is exact.
  const double perp1 = v1.cross(q).squaredNorm();
  const double perp2 = v2.cross(p).squaredNorm();
  double g2 = (b * b <= a * a) ? perp1 - b * b * s12_ : perp2 - a * a * s12_;
  ThreeAxisSinCos out;
  if (g2 < 0) {
    // Rounding below 1e-12 means tangent cones (a single solution); beyond it the target is out of reach.
    if (g2 < -1e-12) out.exact = false;
    g2 = 0;
  }
  const double g = std::sqrt(g2);
  out.singular = std::sqrt(perp1) < kSingular;

  // q2 (about v2, from v3 to c): c's part ⊥ v2 is a·u ± g·n with u = v1 − d·v2; in the plane ⊥ v2,
  // written in the basis (p⊥, v2 × p⊥), it is a·U ± g·N (constants k_), so the two branches are
  // mirror images about U: q2⁻ = 2·φ_U − q2⁺.
  Angle q2[2];
  q2[0] = unitSinCos(a * k_[0] + g * k_[1], a * k_[2] + g * k_[3]);
  // Mirror (c, s) about the direction (cos φ_U, sin φ_U): angle 2φ_U − q.
  q2[1] = {mirror_c2_ * q2[0].c + mirror_s2_ * q2[0].s, mirror_s2_ * q2[0].c - mirror_c2_ * q2[0].s};
  // q1 (about v1, from c to q): c's part ⊥ v1 is b·w ± g·n with w = v2 − d·v1.
  const Eigen::Vector3d q_perp1 = perpendicularPart(v1, q);
  const double e1 = v1.dot(w_.cross(q_perp1)), e2 = v1.dot(n_.cross(q_perp1));
  const double e3 = w_.dot(q_perp1), e4 = n_.dot(q_perp1);
  // q3 (about v3): Rot(v3, q3) = (Rot(v1, q1)·Rot(v2, q2))ᵀ·M, so it turns x3 (⊥ v3) onto
  // y = Rot(v2, −q2)·Rot(v1, −q1)·M·x3 — two vector rotations instead of two matrix products.
  const Eigen::Vector3d Mx3 = M * x3_;
  for (int branch = 0; branch < 2; ++branch) {
    const double gb = branch == 0 ? g : -g;
    const Angle q1 = out.singular ? Angle{1.0, 0.0} : unitSinCos(b * e1 + gb * e2, b * e3 + gb * e4);
    const Eigen::Vector3d y = rotateVector(v2, q2[branch].c, -q2[branch].s, rotateVector(v1, q1.c, -q1.s, Mx3));
    out.s[branch][0] = q1.s, out.c[branch][0] = q1.c;
    out.s[branch][1] = q2[branch].s, out.c[branch][1] = q2[branch].c;
    out.s[branch][2] = v3.dot(x3_.cross(y)), out.c[branch][2] = x3_.dot(y);
  }
  return out;
}

}  // namespace mmmsim::converters

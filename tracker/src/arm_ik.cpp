#include "mmmsim/tracker/arm_ik.hpp"

#include <algorithm>
#include <cmath>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::tracker {

namespace {

// Unit vectors u, v spanning the plane orthogonal to `axis`, u towards the torso's up axis.
void swivelBasis(const Eigen::Matrix3d& R_world_torso, const Eigen::Vector3d& axis, Eigen::Vector3d& u, Eigen::Vector3d& v) {
  Eigen::Vector3d ref = R_world_torso.col(2);
  u = ref - ref.dot(axis) * axis;
  if (u.squaredNorm() < 1e-8) {
    ref = R_world_torso.col(1);
    u = ref - ref.dot(axis) * axis;
  }
  u.normalize();
  v = axis.cross(u);
}

double limitViolation(const HmcGeometry& g, int first, const Eigen::Vector3d& angles) {
  double sum = 0;
  for (int k = 0; k < 3; ++k) {
    sum += std::max(0.0, g.lower[first + k] - angles[k]);
    sum += std::max(0.0, angles[k] - g.upper[first + k]);
  }
  return sum;
}

}  // namespace

double swivelAngle(const Eigen::Matrix3d& R_world_torso, const Eigen::Vector3d& s, const Eigen::Vector3d& e, const Eigen::Vector3d& h) {
  Eigen::Vector3d axis = h - s;
  if (axis.squaredNorm() < 1e-12) return 0;
  axis.normalize();
  Eigen::Vector3d u, v;
  swivelBasis(R_world_torso, axis, u, v);
  const Eigen::Vector3d r = (e - s) - (e - s).dot(axis) * axis;
  return std::atan2(r.dot(v), r.dot(u));
}

ArmIkResult solveArmIk(const HmcGeometry& g, Side side, const Eigen::Matrix3d& R_world_torso, const Eigen::Vector3d& p_shoulder,
                       const Eigen::Vector3d& target, double swivel, const HmcState& current, double point_from_elbow_m) {
  ArmIkResult out;
  const double L1 = g.upper_arm_m, L2 = point_from_elbow_m > 0 ? point_from_elbow_m : g.handCueFromElbow();
  Eigen::Vector3d d = target - p_shoulder;
  double D = d.norm();
  Eigen::Vector3d axis = D > 1e-9 ? Eigen::Vector3d(d / D) : Eigen::Vector3d(-R_world_torso.col(2));
  const double D_min = std::abs(L1 - L2) + 1e-6, D_max = L1 + L2 - 1e-6;
  if (D > D_max || D < D_min) {
    out.reachable = false;
    D = std::clamp(D, D_min, D_max);
  }
  // Elbow on the circle of the two spheres |E − S| = L1, |E − T| = L2.
  const double a = (L1 * L1 - L2 * L2 + D * D) / (2 * D);
  const double r = std::sqrt(std::max(0.0, L1 * L1 - a * a));
  Eigen::Vector3d u, v;
  swivelBasis(R_world_torso, axis, u, v);
  const Eigen::Vector3d p_elbow = p_shoulder + a * axis + r * (std::cos(swivel) * u + std::sin(swivel) * v);
  const Eigen::Vector3d p_hand = p_shoulder + D * axis;

  // Upper arm: z axis points from the elbow to the shoulder; forearm z from the hand to the elbow.
  const Eigen::Vector3d z_ua = (p_shoulder - p_elbow).normalized();
  const Eigen::Vector3d z_fa = (p_elbow - p_hand).normalized();
  const double ce = std::clamp(z_ua.dot(z_fa), -1.0, 1.0);
  const double elbow = std::acos(ce);
  const double se = std::sin(elbow);
  // Current upper-arm frame (for the twist of a straight arm and to pick the Euler branch).
  const int s0 = shoulderIndex(side);
  const Eigen::Matrix3d R_world_ua_now = R_world_torso * composeEuler(kXZY, current.segment<3>(s0));
  Eigen::Vector3d y_ua;
  if (se > 1e-3) {
    // z_fa = −sin e · y_ua + cos e · z_ua.
    y_ua = (ce * z_ua - z_fa) / se;
  } else {
    y_ua = R_world_ua_now.col(1);
  }
  y_ua = (y_ua - y_ua.dot(z_ua) * z_ua).normalized();
  Eigen::Matrix3d R_world_ua;
  R_world_ua.col(1) = y_ua;
  R_world_ua.col(2) = z_ua;
  R_world_ua.col(0) = y_ua.cross(z_ua);
  const Eigen::Matrix3d R_torso_ua = R_world_torso.transpose() * R_world_ua;
  const EulerSolutions sol = decomposeEuler(kXZY, R_torso_ua);
  const Eigen::Vector3d now = current.segment<3>(s0);
  double best_cost = 1e300;
  for (Eigen::Vector3d cand : sol.solution) {
    // The x angle's range exceeds ±π (up to 190°): also try the 2π-shifted copy.
    for (double shift : {0.0, 2 * M_PI, -2 * M_PI}) {
      Eigen::Vector3d c = cand;
      c[0] += shift;
      const double cost = 100.0 * limitViolation(g, s0, c) + (c - now).squaredNorm() * 1e-3;
      if (cost < best_cost) {
        best_cost = cost;
        out.shoulder_xzy = c;
      }
    }
  }
  out.in_limits = limitViolation(g, s0, out.shoulder_xzy) < 1e-9 && elbow <= g.upper[elbowIndex(side)] + 1e-9;
  out.elbow = elbow;
  return out;
}

}  // namespace mmmsim::tracker

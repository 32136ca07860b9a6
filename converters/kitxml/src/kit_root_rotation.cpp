#include "mmmsim/converters/kit_root_rotation.hpp"

#include <cmath>

namespace mmmsim::converters {
namespace {

// Simox's roll-pitch-yaw as an intrinsic sequence: Rz(y)·Ry(p)·Rx(r) with angles (y, p, r).
constexpr EulerSequence kZYX{{Axis::Z, Axis::Y, Axis::X}};

// `angle` moved by whole turns to within π of `hint`.
double unwrapTowards(double angle, double hint) { return hint + wrapAngle(angle - hint); }

Eigen::Vector3d unwrapTowards(const Eigen::Vector3d& angles, const Eigen::Vector3d& hint) {
  return {unwrapTowards(angles[0], hint[0]), unwrapTowards(angles[1], hint[1]), unwrapTowards(angles[2], hint[2])};
}

}  // namespace

Eigen::Vector3d nearestEulerAngles(const EulerSequence& sequence, const Eigen::Matrix3d& R, const Eigen::Vector3d& hint) {
  const EulerSolutions s = decomposeEuler(sequence, R);
  if (s.gimbal_lock) {
    // Only the sum or the difference of the first and last angle is determined: keep the
    // hint's first angle and give the last whatever makes the product R.
    const Eigen::Vector3d base = s.solution[0];
    Eigen::Vector3d best = base;
    double best_err = INFINITY;
    for (const Eigen::Vector3d& sol : s.solution)
      for (double sign : {1.0, -1.0}) {
        const double first = unwrapTowards(hint[0], 0.0);
        const Eigen::Vector3d candidate(first, sol[1], sol[2] + sign * first);
        const double err = (composeEuler(sequence, candidate) - R).norm();
        if (err < best_err - 1e-15) {
          best_err = err;
          best = candidate;
        }
      }
    return unwrapTowards(best, hint);
  }
  const Eigen::Vector3d a = unwrapTowards(s.solution[0], hint);
  const Eigen::Vector3d b = unwrapTowards(s.solution[1], hint);
  return (a - hint).squaredNorm() <= (b - hint).squaredNorm() ? a : b;
}

Eigen::Matrix3d kitRootRotationMatrix(const Eigen::Vector3d& rpy) {
  return composeEuler(kZYX, Eigen::Vector3d(rpy[2], rpy[1], rpy[0]));
}

Eigen::Vector3d mmmRootAnglesFromKit(const Eigen::Vector3d& rpy, const Eigen::Vector3d& hint_xzy) {
  return nearestEulerAngles(kXZY, kitRootRotationMatrix(rpy), hint_xzy);
}

Eigen::Vector3d kitRootRotationFromMmm(const Eigen::Vector3d& xzy, const Eigen::Vector3d& hint_rpy) {
  const Eigen::Vector3d ypr = nearestEulerAngles(kZYX, composeEuler(kXZY, xzy),
                                                 Eigen::Vector3d(hint_rpy[2], hint_rpy[1], hint_rpy[0]));
  return {ypr[2], ypr[1], ypr[0]};
}

}  // namespace mmmsim::converters

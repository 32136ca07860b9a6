#include "mmmsim/core/rotation.hpp"

#include <cctype>
#include <cmath>

namespace mmmsim {
namespace {

int idx(Axis a) { return static_cast<int>(a); }

// +1 when (i, j, k) is a cyclic permutation of (0, 1, 2), −1 otherwise.
double parity(int i, int j) { return ((j - i + 3) % 3 == 1) ? 1.0 : -1.0; }

// Angle of an elementary rotation about axis k, read off the matrix M = R_k(c).
double angleOfAxisRotation(int k, const Eigen::Matrix3d& M) {
  const int k1 = (k + 1) % 3, k2 = (k + 2) % 3;
  return std::atan2(M(k2, k1), M(k1, k1));
}

}  // namespace

Eigen::Matrix3d axisRotation(Axis axis, double a) {
  const double c = std::cos(a), s = std::sin(a);
  Eigen::Matrix3d R;
  switch (axis) {
    case Axis::X: R << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case Axis::Y: R << c, 0, s, 0, 1, 0, -s, 0, c; break;
    case Axis::Z: R << c, -s, 0, s, c, 0, 0, 0, 1; break;
  }
  return R;
}

std::string EulerSequence::name() const {
  std::string out;
  for (Axis a : axis) out += "XYZ"[idx(a)];
  return out;
}

std::optional<EulerSequence> EulerSequence::parse(std::string_view text) {
  std::array<Axis, 3> axes{};
  int n = 0;
  for (char ch : text) {
    if (ch == '\'' || ch == '-' || ch == ' ') continue;
    const char up = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
    if (up < 'X' || up > 'Z' || n == 3) return std::nullopt;
    axes[n++] = static_cast<Axis>(up - 'X');
  }
  if (n != 3 || axes[0] == axes[1] || axes[1] == axes[2]) return std::nullopt;
  return EulerSequence{axes};
}

const std::array<EulerSequence, 12>& EulerSequence::all() {
  using A = Axis;
  static const std::array<EulerSequence, 12> sequences{{
      {{A::X, A::Y, A::Z}}, {{A::X, A::Z, A::Y}}, {{A::Y, A::X, A::Z}}, {{A::Y, A::Z, A::X}},
      {{A::Z, A::X, A::Y}}, {{A::Z, A::Y, A::X}}, {{A::X, A::Y, A::X}}, {{A::X, A::Z, A::X}},
      {{A::Y, A::X, A::Y}}, {{A::Y, A::Z, A::Y}}, {{A::Z, A::X, A::Z}}, {{A::Z, A::Y, A::Z}},
  }};
  return sequences;
}

Eigen::Matrix3d composeEuler(const EulerSequence& seq, const Eigen::Vector3d& q) {
  return axisRotation(seq.axis[0], q[0]) * axisRotation(seq.axis[1], q[1]) *
         axisRotation(seq.axis[2], q[2]);
}

double wrapAngle(double a) {
  double w = std::remainder(a, 2.0 * M_PI);  // in [−π, π]
  if (w <= -M_PI) w += 2.0 * M_PI;
  return w;
}

double rotationDistance(const Eigen::Matrix3d& R_a, const Eigen::Matrix3d& R_b) {
  // atan2 of (|axis·sin|, cos) stays accurate for tiny and for near-π angles.
  const Eigen::Matrix3d D = R_a.transpose() * R_b;
  const Eigen::Vector3d v(D(2, 1) - D(1, 2), D(0, 2) - D(2, 0), D(1, 0) - D(0, 1));
  return std::atan2(0.5 * v.norm(), 0.5 * (D.trace() - 1.0));
}

EulerSolutions decomposeEuler(const EulerSequence& seq, const Eigen::Matrix3d& R) {
  const int i = idx(seq.axis[0]), j = idx(seq.axis[1]);
  constexpr double kLock = 1e-14;  // below this the first angle is unobservable; forcing it to 0 costs < 1e-13
  EulerSolutions out;
  double a = 0, b = 0;
  if (seq.isTaitBryan()) {
    const int k = idx(seq.axis[2]);
    const double s = parity(i, j);
    const double cb = std::hypot(R(j, k), R(k, k));
    b = std::atan2(s * R(i, k), cb);
    out.gimbal_lock = cb < kLock;
    a = out.gimbal_lock ? 0.0 : std::atan2(-s * R(j, k), R(k, k));
  } else {
    const int k = 3 - i - j;
    const double s = parity(i, j);
    const double sb = std::hypot(R(i, j), R(i, k));
    b = std::atan2(sb, R(i, i));
    out.gimbal_lock = sb < kLock;
    a = out.gimbal_lock ? 0.0 : std::atan2(R(j, i), -s * R(k, i));
  }
  // The last angle comes from what is left of R after the first two: this keeps the
  // recomposition exact even right next to gimbal lock.
  auto lastAngle = [&](double a_, double b_) {
    const Eigen::Matrix3d M = (axisRotation(seq.axis[0], a_) * axisRotation(seq.axis[1], b_)).transpose() * R;
    return angleOfAxisRotation(idx(seq.axis[2]), M);
  };
  out.solution[0] = Eigen::Vector3d(wrapAngle(a), wrapAngle(b), wrapAngle(lastAngle(a, b)));
  const double a2 = out.gimbal_lock ? 0.0 : wrapAngle(a + M_PI);
  const double b2 = seq.isTaitBryan() ? wrapAngle(M_PI - b) : wrapAngle(-b);
  out.solution[1] = Eigen::Vector3d(a2, b2, wrapAngle(lastAngle(a2, b2)));
  return out;
}

}  // namespace mmmsim

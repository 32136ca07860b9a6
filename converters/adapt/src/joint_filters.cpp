#include "joint_filters.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/converters/vector_math.hpp"
#include "mmmsim/core/rotation.hpp"

namespace mmmsim::adapt::detail {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;

/// Nearest representative of `angle_rad` + 2πm to `reference_rad`.
inline double nearestRepresentative(double angle_rad, double reference_rad) {
  return angle_rad + kTwoPi * std::nearbyint((reference_rad - angle_rad) / kTwoPi);
}

Eigen::Quaterniond axisQuaternion(Axis axis, double angle_rad) {
  Eigen::Quaterniond q(std::cos(0.5 * angle_rad), 0, 0, 0);
  q.coeffs()[static_cast<int>(axis)] = std::sin(0.5 * angle_rad);  // coeffs() is (x, y, z, w)
  return q;
}

/// The rotation of an Euler sequence as a quaternion (= composeEuler, without the matrix).
Eigen::Quaterniond sequenceQuaternion(const EulerSequence& seq, const Eigen::Vector3d& angles_rad) {
  return axisQuaternion(seq.axis[0], angles_rad[0]) * axisQuaternion(seq.axis[1], angles_rad[1]) *
         axisQuaternion(seq.axis[2], angles_rad[2]);
}

/// Euler angles of R (the joint's sequence) nearest `original`, by core's decomposeEuler and
/// chooseBranch (no limits). At exact gimbal lock core puts the whole free rotation into the last
/// angle; the original's first angle is kept instead and the last one takes the rest.
Eigen::Vector3d nearestEuler(const EulerSequence& seq, const Eigen::Matrix3d& R, const Eigen::Vector3d& original) {
  EulerSolutions sol = decomposeEuler(seq, R);
  if (sol.gimbal_lock) {
    Eigen::Vector3d best = sol.solution[0];
    double best_distance = rotationDistance(composeEuler(seq, best), R);
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector3d c(original[0], sol.solution[0][1], sol.solution[0][2] + sign * original[0]);
      const double d = rotationDistance(composeEuler(seq, c), R);
      if (d < best_distance) best = c, best_distance = d;
    }
    sol.solution = {best, best};
  }
  std::array<Eigen::Vector3d, 2> candidates = sol.solution;
  const std::array<converters::AngleRange, 3> unlimited{};
  return candidates[converters::chooseBranch<3>(candidates, unlimited, &original).index];
}

/// Loads frames [f0, f0 + len) of the joint's free angles from `m` into ws.chunk_in (zeros for the
/// fixed angles) and their quaternions into `q`.
void loadChunk(const JointSpec& spec, const Motion& m, int f0, int len, JointFilterWorkspace& ws,
               std::array<std::vector<double>, 3>& triple, QuaternionColumns& q) {
  for (auto& t : triple) t.resize(static_cast<size_t>(len));
  for (int i = 0; i < len; ++i) {
    const double* row = &m.frames(f0 + i, spec.offset);
    int k = 0;
    for (int a = 0; a < 3; ++a) triple[a][i] = spec.free[a] ? row[k++] : 0.0;
  }
  if (spec.sequence == kXZY) {
    xzyToQuaternions(triple[0].data(), triple[1].data(), triple[2].data(), len, q, ws.conversion_scratch);
    return;
  }
  q.resize(len);
  for (int i = 0; i < len; ++i) {
    const Eigen::Quaterniond qi = sequenceQuaternion(spec.sequence, Eigen::Vector3d(triple[0][i], triple[1][i], triple[2][i]));
    q.w[i] = qi.w(), q.x[i] = qi.x(), q.y[i] = qi.y(), q.z[i] = qi.z();
  }
}

/// ws.change[i] = angle of q_a[i]ᵀ·q_b[i] [rad] (unit quaternions, either sign).
void quaternionChanges(const QuaternionColumns& a, const QuaternionColumns& b, JointFilterWorkspace& ws) {
  const int len = a.size();
  for (int i = 0; i < len; ++i) {
    const Eigen::Quaterniond d = Eigen::Quaterniond(a.w[i], a.x[i], a.y[i], a.z[i]).conjugate() *
                                 Eigen::Quaterniond(b.w[i], b.x[i], b.y[i], b.z[i]);
    ws.dist_y[i] = d.vec().norm();
    ws.dist_x[i] = std::abs(d.w());
  }
  converters::atan2Batch(ws.dist_y.data(), ws.dist_x.data(), ws.change.data(), len);
  for (int i = 0; i < len; ++i) ws.change[i] *= 2.0;
}

/// Marks the chunk's changed frames; returns the chunk's largest change.
double recordChanges(int f0, int len, JointFilterWorkspace& ws) {
  double worst = 0;
  for (int i = 0; i < len; ++i) {
    worst = std::max(worst, ws.change[i]);
    if (ws.change[i] > kChangedThreshold) ws.changed[static_cast<size_t>(f0 + i)] = 1;
  }
  return worst;
}

double filterTranslation(const JointSpec& spec, const SosFilter& filter, const Motion& in, Motion& out, JointFilterWorkspace& ws) {
  const int n = ws.n, dof = spec.dof();
  for (int k = 0; k < dof; ++k) {
    double* y = ws.column[k].data();
    for (int f = 0; f < n; ++f) y[f] = in.frames(f, spec.offset + k);
    filtfiltInPlace(filter, y, n, ws.filter_scratch);
  }
  double worst = 0;
  for (int f0 = 0; f0 < n; f0 += kChunkFrames) {
    const int len = std::min(kChunkFrames, n - f0);
    for (int i = 0; i < len; ++i) {
      const int f = f0 + i;
      double squared = 0;
      for (int k = 0; k < dof; ++k) {
        const double y = ws.column[k][f];
        squared += (y - in.frames(f, spec.offset + k)) * (y - in.frames(f, spec.offset + k));
        out.frames(f, spec.offset + k) = y;
      }
      ws.change[i] = std::sqrt(squared);
    }
    worst = std::max(worst, recordChanges(f0, len, ws));
  }
  return worst;
}

/// 1- and 2-DoF rotations: each angle unwrapped (np.unwrap), filtered, and moved to the 2π class
/// nearest the original.
double filterAngles(const JointSpec& spec, const SosFilter& filter, const Motion& in, Motion& out, JointFilterWorkspace& ws) {
  const int n = ws.n, dof = spec.dof();
  for (int k = 0; k < dof; ++k) {
    const int src = spec.offset + k;
    double* y = ws.column[k].data();
    double turns = 0;  // steps of π or more are taken the short way round
    y[0] = in.frames(0, src);
    for (int f = 1; f < n; ++f) {
      const double step = in.frames(f, src) - in.frames(f - 1, src);
      if (std::abs(step) >= M_PI) turns -= std::nearbyint(step / kTwoPi);
      y[f] = in.frames(f, src) + kTwoPi * turns;
    }
    filtfiltInPlace(filter, y, n, ws.filter_scratch);
    for (int f = 0; f < n; ++f) out.frames(f, src) = nearestRepresentative(y[f], in.frames(f, src));
  }
  double worst = 0;
  for (int f0 = 0; f0 < n; f0 += kChunkFrames) {
    const int len = std::min(kChunkFrames, n - f0);
    if (dof == 1) {
      for (int i = 0; i < len; ++i) ws.change[i] = std::abs(wrapAngle(out.frames(f0 + i, spec.offset) - in.frames(f0 + i, spec.offset)));
    } else {
      loadChunk(spec, in, f0, len, ws, ws.chunk_in, ws.q_in);
      loadChunk(spec, out, f0, len, ws, ws.chunk_out, ws.q_out);
      quaternionChanges(ws.q_in, ws.q_out, ws);
    }
    worst = std::max(worst, recordChanges(f0, len, ws));
  }
  return worst;
}

/// 3-DoF rotations: sign-continuous quaternions, filtered component-wise, normalised, decomposed
/// back nearest the original angles.
double filterBall(const JointSpec& spec, const SosFilter& filter, const Motion& in, Motion& out, JointFilterWorkspace& ws) {
  const int n = ws.n;
  std::array<double*, 4> q{ws.column[0].data(), ws.column[1].data(), ws.column[2].data(), ws.column[3].data()};
  double previous[4] = {1, 0, 0, 0};
  for (int f0 = 0; f0 < n; f0 += kChunkFrames) {
    const int len = std::min(kChunkFrames, n - f0);
    loadChunk(spec, in, f0, len, ws, ws.chunk_in, ws.q_in);
    for (int i = 0; i < len; ++i) {
      double c[4] = {ws.q_in.w[i], ws.q_in.x[i], ws.q_in.y[i], ws.q_in.z[i]};
      const double dot = c[0] * previous[0] + c[1] * previous[1] + c[2] * previous[2] + c[3] * previous[3];
      const double sign = (f0 + i > 0 && dot < 0) ? -1.0 : 1.0;  // q and −q: keep the one nearer the previous frame
      for (int k = 0; k < 4; ++k) q[k][f0 + i] = previous[k] = sign * c[k];
    }
  }
  for (double* component : q) filtfiltInPlace(filter, component, n, ws.filter_scratch);

  const bool fast = spec.sequence == kXZY;
  double worst = 0;
  for (int f0 = 0; f0 < n; f0 += kChunkFrames) {
    const int len = std::min(kChunkFrames, n - f0);
    QuaternionColumns& qf = ws.q_out;
    qf.resize(len);
    for (int i = 0; i < len; ++i) {
      const int f = f0 + i;
      const double inv = 1.0 / std::sqrt(q[0][f] * q[0][f] + q[1][f] * q[1][f] + q[2][f] * q[2][f] + q[3][f] * q[3][f]);
      qf.w[i] = q[0][f] * inv, qf.x[i] = q[1][f] * inv, qf.y[i] = q[2][f] * inv, qf.z[i] = q[3][f] * inv;
    }
    loadChunk(spec, in, f0, len, ws, ws.chunk_in, ws.q_in);
    quaternionChanges(ws.q_in, qf, ws);
    std::array<std::vector<double>, 3>& result = ws.chunk_out;
    for (auto& r : result) r.resize(static_cast<size_t>(len));
    if (fast) quaternionsToXzy(qf, result[0].data(), result[1].data(), result[2].data(), ws.conversion_scratch);
    for (int i = 0; i < len; ++i) {
      if (ws.change[i] < kUnchangedRotation) continue;  // out still holds the original angles
      const Eigen::Vector3d original(ws.chunk_in[0][i], ws.chunk_in[1][i], ws.chunk_in[2][i]);
      Eigen::Vector3d angles;
      if (fast && !std::isnan(result[0][i])) {
        // decomposeEuler's two Tait-Bryan solutions, (α, β, γ) and (α + π, π − β, γ + π), each angle
        // moved to its 2π representative nearest the original; the nearer triple wins (the first on
        // a tie): chooseBranch's rule without limits, written out for the hot path.
        const double other[3] = {result[0][i] + M_PI, M_PI - result[1][i], result[2][i] + M_PI};
        Eigen::Vector3d first, second;
        for (int k = 0; k < 3; ++k) {
          first[k] = nearestRepresentative(result[k][i], original[k]);
          second[k] = nearestRepresentative(other[k], original[k]);
        }
        angles = (second - original).squaredNorm() < (first - original).squaredNorm() ? second : first;
      } else {
        angles = nearestEuler(spec.sequence, Eigen::Quaterniond(qf.w[i], qf.x[i], qf.y[i], qf.z[i]).toRotationMatrix(), original);
      }
      double* row = &out.frames(f0 + i, spec.offset);
      for (int k = 0; k < 3; ++k) row[k] = angles[k];
    }
    worst = std::max(worst, recordChanges(f0, len, ws));
  }
  return worst;
}

}  // namespace

JointFilterWorkspace::JointFilterWorkspace(int frames) : n(frames), changed(static_cast<size_t>(frames), 0) {
  for (auto& c : column) c.resize(static_cast<size_t>(frames));
  for (auto* v : {&dist_y, &dist_x, &change}) v->resize(kChunkFrames);
}

double filterJoint(const JointSpec& spec, const SosFilter& filter, const Motion& in, Motion& out, JointFilterWorkspace& ws) {
  if (spec.kind == JointKind::Translation) return filterTranslation(spec, filter, in, out, ws);
  if (spec.dof() == 3) return filterBall(spec, filter, in, out, ws);
  return filterAngles(spec, filter, in, out, ws);
}

}  // namespace mmmsim::adapt::detail

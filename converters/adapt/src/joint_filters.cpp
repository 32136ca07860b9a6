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

/// Nearest representative of `angle_rad` + 2πm to `reference_rad` (within π: the angle
/// itself, without the libm call).
inline double nearestRepresentative(double angle_rad, double reference_rad) {
  const double d = reference_rad - angle_rad;
  if (std::abs(d) <= M_PI) return angle_rad;
  return angle_rad + kTwoPi * std::nearbyint(d / kTwoPi);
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

}  // namespace

ChannelSet::ChannelSet(const JointLayout& layout, int frames) : frames_(frames) {
  int c = 0;
  for (const JointSpec& spec : layout.joints()) {
    const Kind kind = spec.kind == JointKind::Translation ? Kind::Translation : spec.dof() == 3 ? Kind::Quaternion : Kind::Angles;
    joints_.push_back({&spec, kind, c});
    c += kind == Kind::Quaternion ? 4 : spec.dof();
  }
  columns_.resize(frames, c);
  carry_.assign(static_cast<size_t>(c), 0.0);
  turns_.assign(static_cast<size_t>(c), 0.0);
  for (auto* v : {&dist_y_, &dist_x_, &change_}) v->resize(kChunkFrames);
  for (auto& t : triple_) t.resize(kChunkFrames);
  for (auto& r : result_) r.resize(kChunkFrames);
}

void ChannelSet::quaternionsOf(const Joint& joint, const Motion& m, int f0, int len, QuaternionColumns& q) {
  const JointSpec& spec = *joint.spec;
  for (int i = 0; i < len; ++i) {
    const double* row = &m.frames(f0 + i, spec.offset);
    int k = 0;
    for (int a = 0; a < 3; ++a) triple_[a][i] = spec.free[a] ? row[k++] : 0.0;
  }
  if (spec.sequence == kXZY) {
    xzyToQuaternions(triple_[0].data(), triple_[1].data(), triple_[2].data(), len, q, conversion_scratch_);
    return;
  }
  q.resize(len);
  for (int i = 0; i < len; ++i) {
    const Eigen::Quaterniond qi = sequenceQuaternion(spec.sequence, Eigen::Vector3d(triple_[0][i], triple_[1][i], triple_[2][i]));
    q.w[i] = qi.w(), q.x[i] = qi.x(), q.y[i] = qi.y(), q.z[i] = qi.z();
  }
}

void ChannelSet::quaternionChanges(const QuaternionColumns& a, const QuaternionColumns& b) {
  const int len = a.size();
  const double *__restrict aw = a.w.data(), *__restrict ax = a.x.data(), *__restrict ay = a.y.data(), *__restrict az = a.z.data();
  const double *__restrict bw = b.w.data(), *__restrict bx = b.x.data(), *__restrict by = b.y.data(), *__restrict bz = b.z.data();
  double *__restrict dy = dist_y_.data(), *__restrict dx = dist_x_.data();
  for (int i = 0; i < len; ++i) {
    // d = conj(a)·b: w = a_w b_w + a_v·b_v, v = a_w b_v − b_w a_v − a_v × b_v
    const double w = aw[i] * bw[i] + ax[i] * bx[i] + ay[i] * by[i] + az[i] * bz[i];
    const double x = aw[i] * bx[i] - bw[i] * ax[i] - (ay[i] * bz[i] - az[i] * by[i]);
    const double y = aw[i] * by[i] - bw[i] * ay[i] - (az[i] * bx[i] - ax[i] * bz[i]);
    const double z = aw[i] * bz[i] - bw[i] * az[i] - (ax[i] * by[i] - ay[i] * bx[i]);
    dy[i] = std::sqrt(x * x + y * y + z * z);
    dx[i] = std::abs(w);
  }
  converters::atan2Batch(dist_y_.data(), dist_x_.data(), change_.data(), len);
  for (int i = 0; i < len; ++i) change_[i] *= 2.0;
}

void ChannelSet::loadChunk(const Motion& in, int f0, int len) {
  for (const Joint& joint : joints_) {
    const JointSpec& spec = *joint.spec;
    const int c0 = joint.first_channel;
    if (joint.kind == Kind::Translation) {
      for (int k = 0; k < spec.dof(); ++k) {
        double* y = &columns_(f0, c0 + k);
        for (int i = 0; i < len; ++i) y[i] = in.frames(f0 + i, spec.offset + k);
      }
    } else if (joint.kind == Kind::Angles) {
      for (int k = 0; k < spec.dof(); ++k) {
        const int c = c0 + k;
        double* y = &columns_(f0, c);
        double previous = f0 == 0 ? in.frames(0, spec.offset + k) : carry_[c], turns = turns_[c];
        for (int i = 0; i < len; ++i) {
          const double x = in.frames(f0 + i, spec.offset + k);
          const double step = x - previous;
          if (std::abs(step) >= M_PI) turns -= std::nearbyint(step / kTwoPi);  // np.unwrap: the short way round
          y[i] = x + kTwoPi * turns;
          previous = x;
        }
        carry_[c] = previous, turns_[c] = turns;
      }
    } else {
      quaternionsOf(joint, in, f0, len, q_a_);
      double* q[4] = {&columns_(f0, c0), &columns_(f0, c0 + 1), &columns_(f0, c0 + 2), &columns_(f0, c0 + 3)};
      double* previous = &carry_[c0];
      for (int i = 0; i < len; ++i) {
        const double c[4] = {q_a_.w[i], q_a_.x[i], q_a_.y[i], q_a_.z[i]};
        const double dot = c[0] * previous[0] + c[1] * previous[1] + c[2] * previous[2] + c[3] * previous[3];
        const double sign = (f0 + i > 0 && dot < 0) ? -1.0 : 1.0;  // q ≡ −q: the one nearer the previous frame
        for (int k = 0; k < 4; ++k) q[k][i] = previous[k] = sign * c[k];
      }
    }
  }
}

void ChannelSet::load(const Motion& in) {
  for (int f0 = 0; f0 < frames_; f0 += kChunkFrames) loadChunk(in, f0, std::min(kChunkFrames, frames_ - f0));
}

void ChannelSet::filter(const SosFilter& filter) {
  for (int c0 = 0; c0 < channelCount(); c0 += kLanes) {
    const int count = std::min(kLanes, channelCount() - c0);
    double* x[kLanes];
    for (int l = 0; l < count; ++l) x[l] = columns_.col(c0 + l).data();
    filtfiltInPlace(filter, x, count, frames_, filter_scratch_);
  }
}

void ChannelSet::storeBall(const Joint& joint, const Motion& in, Motion& out, int f0, int len) {
  const JointSpec& spec = *joint.spec;
  const int c0 = joint.first_channel;
  QuaternionColumns& qf = q_b_;
  qf.resize(len);
  {
    const double *__restrict w = &columns_(f0, c0), *__restrict x = &columns_(f0, c0 + 1), *__restrict y = &columns_(f0, c0 + 2),
                             *__restrict z = &columns_(f0, c0 + 3);
    double *__restrict ow = qf.w.data(), *__restrict ox = qf.x.data(), *__restrict oy = qf.y.data(), *__restrict oz = qf.z.data();
    for (int i = 0; i < len; ++i) {
      const double inv = 1.0 / std::sqrt(w[i] * w[i] + x[i] * x[i] + y[i] * y[i] + z[i] * z[i]);
      ow[i] = w[i] * inv, ox[i] = x[i] * inv, oy[i] = y[i] * inv, oz[i] = z[i] * inv;
    }
  }
  quaternionsOf(joint, in, f0, len, q_a_);  // leaves the original angles in triple_
  quaternionChanges(q_a_, qf);
  const bool fast = spec.sequence == kXZY;
  if (fast) quaternionsToXzy(qf, result_[0].data(), result_[1].data(), result_[2].data(), conversion_scratch_);
  for (int i = 0; i < len; ++i) {
    if (change_[i] < kUnchangedRotation) {
      change_[i] = 0.0;  // out still holds the original angles
      continue;
    }
    const Eigen::Vector3d original(triple_[0][i], triple_[1][i], triple_[2][i]);
    Eigen::Vector3d angles;
    if (fast && !std::isnan(result_[0][i])) {
      // decomposeEuler's two Tait-Bryan solutions, (α, β, γ) and (α + π, π − β, γ + π), each angle
      // moved to its 2π representative nearest the original; the nearer triple wins (the first on a
      // tie): chooseBranch's rule without limits, written out for the hot path.
      Eigen::Vector3d first;
      for (int k = 0; k < 3; ++k) first[k] = nearestRepresentative(result_[k][i], original[k]);
      // Within 0.9 rad of the original in every angle the first wins outright: the second's α is
      // then ≥ π − 0.9 away, (π − 0.9)² > 3 · 0.9².
      if ((first - original).cwiseAbs().maxCoeff() < 0.9) {
        angles = first;
      } else {
        const double other[3] = {result_[0][i] + M_PI, M_PI - result_[1][i], result_[2][i] + M_PI};
        Eigen::Vector3d second;
        for (int k = 0; k < 3; ++k) second[k] = nearestRepresentative(other[k], original[k]);
        angles = (second - original).squaredNorm() < (first - original).squaredNorm() ? second : first;
      }
    } else {
      angles = nearestEuler(spec.sequence, Eigen::Quaterniond(qf.w[i], qf.x[i], qf.y[i], qf.z[i]).toRotationMatrix(), original);
    }
    double* row = &out.frames(f0 + i, spec.offset);
    for (int k = 0; k < 3; ++k) row[k] = angles[k];
  }
}

std::vector<double> ChannelSet::store(const Motion& in, Motion& out, std::vector<std::uint8_t>& changed) {
  std::vector<double> max_change(joints_.size(), 0.0);
  changed.assign(static_cast<size_t>(frames_), 0);
  for (int f0 = 0; f0 < frames_; f0 += kChunkFrames) {
    const int len = std::min(kChunkFrames, frames_ - f0);
    for (size_t j = 0; j < joints_.size(); ++j) {
      const Joint& joint = joints_[j];
      const JointSpec& spec = *joint.spec;
      const int c0 = joint.first_channel;
      if (joint.kind == Kind::Translation) {
        for (int i = 0; i < len; ++i) {
          double squared = 0;
          for (int k = 0; k < spec.dof(); ++k) {
            const double y = columns_(f0 + i, c0 + k), delta = y - in.frames(f0 + i, spec.offset + k);
            squared += delta * delta;
            out.frames(f0 + i, spec.offset + k) = y;
          }
          change_[i] = std::sqrt(squared);
        }
      } else if (joint.kind == Kind::Angles) {
        for (int k = 0; k < spec.dof(); ++k)
          for (int i = 0; i < len; ++i)
            out.frames(f0 + i, spec.offset + k) = nearestRepresentative(columns_(f0 + i, c0 + k), in.frames(f0 + i, spec.offset + k));
        if (spec.dof() == 1) {
          for (int i = 0; i < len; ++i) {
            const double delta = out.frames(f0 + i, spec.offset) - in.frames(f0 + i, spec.offset);
            change_[i] = std::abs(nearestRepresentative(delta, 0.0));
          }
        } else {
          quaternionsOf(joint, in, f0, len, q_a_);
          quaternionsOf(joint, out, f0, len, q_b_);
          quaternionChanges(q_a_, q_b_);
        }
      } else {
        storeBall(joint, in, out, f0, len);
      }
      for (int i = 0; i < len; ++i) {
        max_change[j] = std::max(max_change[j], change_[i]);
        if (change_[i] > kChangedThreshold) changed[static_cast<size_t>(f0 + i)] = 1;
      }
    }
  }
  return max_change;
}

}  // namespace mmmsim::adapt::detail

#include "mmmsim/converters/adapt/capture_filter.hpp"

#include <fmt/format.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "butterworth.hpp"
#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"

namespace mmmsim::adapt {
namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kChangedThreshold = 1e-9;    ///< rad or mm: a frame counts as changed above this
constexpr double kUnchangedRotation = 1e-12;  ///< rad: below this the original Euler angles are kept

enum class Channels { Translation, Quaternion, Angles };

/// How one joint of the layout is filtered: which of the work matrix's columns carry it.
struct JointPlan {
  const JointSpec* spec = nullptr;
  Channels kind = Channels::Angles;
  int first_column = 0;  ///< translation: 3 columns; quaternion: 4 (w, x, y, z); angles: dof()
};

Eigen::Quaterniond axisQuaternion(Axis axis, double angle_rad) {
  Eigen::Quaterniond q(std::cos(0.5 * angle_rad), 0, 0, 0);
  q.coeffs()[static_cast<int>(axis)] = std::sin(0.5 * angle_rad);  // coeffs() is (x, y, z, w)
  return q;
}

/// The joint's full Euler triple: its free angles from `values`, zero for the fixed ones.
Eigen::Vector3d eulerTriple(const JointSpec& spec, const double* values) {
  Eigen::Vector3d angles = Eigen::Vector3d::Zero();
  int k = 0;
  for (int i = 0; i < 3; ++i)
    if (spec.free[i]) angles[i] = values[k++];
  return angles;
}

/// The rotation of the joint's Euler sequence as a quaternion (= composeEuler, without the matrix).
Eigen::Quaterniond jointQuaternion(const EulerSequence& seq, const Eigen::Vector3d& angles_rad) {
  return axisQuaternion(seq.axis[0], angles_rad[0]) * axisQuaternion(seq.axis[1], angles_rad[1]) *
         axisQuaternion(seq.axis[2], angles_rad[2]);
}

/// Angle of q_aᵀ·q_b in [0, π] (unit quaternions, either sign).
double quaternionDistance(const Eigen::Quaterniond& q_a, const Eigen::Quaterniond& q_b) {
  const Eigen::Quaterniond d = q_a.conjugate() * q_b;
  return 2.0 * std::atan2(d.vec().norm(), std::abs(d.w()));
}

/// Euler angles of R (the joint's sequence) nearest `original` (both solutions, 2π representatives).
/// At exact gimbal lock core puts the whole free rotation into the last angle; the original's first
/// angle is kept instead and the last one takes the rest (whichever sign recomposes R).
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
  const converters::BranchChoice choice = converters::chooseBranch<3>(candidates, unlimited, &original);
  return candidates[choice.index];
}

void checkOptions(const FilterOptions& options) {
  if (!std::isfinite(options.cutoff_hz) || options.cutoff_hz < 0)
    throw UsageError(fmt::format("capture filter: cutoff {} Hz must be a finite number ≥ 0 (0 = off)", options.cutoff_hz));
  if (options.order < 1 || options.order > 16)
    throw UsageError(fmt::format("capture filter: order {} is outside 1…16", options.order));
}

double checkTiming(const Motion& mmm, int order) {
  const int n = mmm.frameCount();
  const int pad = 3 * (order + 1), min_frames = pad + 1;  // = SosFilter::minPad(), minFrames()
  if (n < min_frames)
    throw InputError(fmt::format("capture filter: the motion has {} frames; an order-{} zero-phase filter needs at least {} "
                                 "(at least {} frames of padding at each end, plus one)",
                                 n, order, min_frames, pad));
  const TimingInfo timing = timingOf(mmm);
  if (timing.rate_hz <= 0 || timing.min_step_ms <= 0)
    throw InputError(fmt::format("capture filter: timestamps are not strictly increasing (smallest step {} ms)", timing.min_step_ms));
  if (!timing.regular) {
    const double median_ms = 1000.0 / timing.rate_hz;
    const double worst_ms = std::abs(timing.max_step_ms - median_ms) >= std::abs(timing.min_step_ms - median_ms)
                                ? timing.max_step_ms
                                : timing.min_step_ms;
    throw InputError(fmt::format("capture filter: timestamps are irregular: median step {:.6g} ms, worst step {:.6g} ms "
                                 "(more than 1 % off); resample the motion first",
                                 median_ms, worst_ms));
  }
  return timing.rate_hz;
}

void checkFinite(const Motion& mmm) {
  if (mmm.frames.allFinite()) return;
  for (int f = 0; f < mmm.frameCount(); ++f)
    for (int i = 0; i < mmm.dof(); ++i)
      if (!std::isfinite(mmm.frames(f, i)))
        throw InputError(fmt::format("capture filter: frame {} (t = {} ms), {}: value {} is not finite", f,
                                     mmm.timestamps_ms[f], mmm.layout->componentName(i), mmm.frames(f, i)));
}

std::vector<JointPlan> planColumns(const JointLayout& layout, int* columns) {
  std::vector<JointPlan> plan;
  int c = 0;
  for (const JointSpec& spec : layout.joints()) {
    JointPlan p{&spec, Channels::Angles, c};
    if (spec.kind == JointKind::Translation) {
      p.kind = Channels::Translation;
      c += spec.dof();
    } else if (spec.dof() == 3) {
      p.kind = Channels::Quaternion;
      c += 4;
    } else {
      c += spec.dof();
    }
    plan.push_back(p);
  }
  *columns = c;
  return plan;
}

/// Copies the motion into column-major channels: translations as they are, 3-DoF rotations as
/// sign-continuous quaternions (w, x, y, z), other angles unwrapped.
void fillColumns(const Motion& mmm, const std::vector<JointPlan>& plan, Eigen::MatrixXd& work) {
  const int n = mmm.frameCount();
  for (const JointPlan& p : plan) {
    const JointSpec& spec = *p.spec;
    if (p.kind == Channels::Quaternion) {
      Eigen::Quaterniond previous(1, 0, 0, 0);
      for (int f = 0; f < n; ++f) {
        Eigen::Quaterniond q = jointQuaternion(spec.sequence, eulerTriple(spec, &mmm.frames(f, spec.offset)));
        if (f > 0 && q.dot(previous) < 0) q.coeffs() = -q.coeffs();
        work(f, p.first_column) = q.w();
        work(f, p.first_column + 1) = q.x();
        work(f, p.first_column + 2) = q.y();
        work(f, p.first_column + 3) = q.z();
        previous = q;
      }
      continue;
    }
    for (int k = 0; k < spec.dof(); ++k) {
      const int col = p.first_column + k;
      const int src = spec.offset + k;
      if (p.kind == Channels::Translation) {
        for (int f = 0; f < n; ++f) work(f, col) = mmm.frames(f, src);
        continue;
      }
      double turns = 0;  // np.unwrap: steps of π or more are taken the short way round
      work(0, col) = mmm.frames(0, src);
      for (int f = 1; f < n; ++f) {
        const double step = mmm.frames(f, src) - mmm.frames(f - 1, src);
        if (std::abs(step) >= M_PI) turns -= std::nearbyint(step / kTwoPi);
        work(f, col) = mmm.frames(f, src) + kTwoPi * turns;
      }
    }
  }
}

/// Writes the filtered channels back into `out` (which starts as a copy of the input) and records
/// the changes.
void writeBack(const Motion& mmm, const std::vector<JointPlan>& plan, const Eigen::MatrixXd& before,
               const Eigen::MatrixXd& work, Motion& out, FilterReport& report) {
  const int n = mmm.frameCount();
  std::vector<std::uint8_t> changed(static_cast<size_t>(n), 0);
  report.max_change_per_joint.clear();
  for (const JointPlan& p : plan) {
    const JointSpec& spec = *p.spec;
    const int c0 = p.first_column;
    double max_change = 0;
    for (int f = 0; f < n; ++f) {
      double change = 0;
      double* row = &out.frames(f, spec.offset);
      if (p.kind == Channels::Translation) {
        Eigen::Vector3d delta = Eigen::Vector3d::Zero();
        for (int k = 0; k < spec.dof(); ++k) {
          row[k] = work(f, c0 + k);
          delta[k] = row[k] - mmm.frames(f, spec.offset + k);
        }
        change = delta.norm();
      } else if (p.kind == Channels::Quaternion) {
        const Eigen::Quaterniond q_in(before(f, c0), before(f, c0 + 1), before(f, c0 + 2), before(f, c0 + 3));
        const Eigen::Quaterniond q_out =
            Eigen::Quaterniond(work(f, c0), work(f, c0 + 1), work(f, c0 + 2), work(f, c0 + 3)).normalized();
        change = quaternionDistance(q_in, q_out);
        if (change >= kUnchangedRotation) {
          const Eigen::Vector3d original(row[0], row[1], row[2]);
          const Eigen::Vector3d angles = nearestEuler(spec.sequence, q_out.toRotationMatrix(), original);
          for (int k = 0; k < 3; ++k) row[k] = angles[k];
        }
      } else {
        const Eigen::Vector3d original = eulerTriple(spec, row);
        for (int k = 0; k < spec.dof(); ++k) {
          const double y = work(f, c0 + k);
          row[k] = y + kTwoPi * std::nearbyint((row[k] - y) / kTwoPi);
        }
        change = spec.dof() == 1 ? std::abs(wrapAngle(row[0] - original[0]))
                                 : quaternionDistance(jointQuaternion(spec.sequence, original),
                                                      jointQuaternion(spec.sequence, eulerTriple(spec, row)));
      }
      max_change = std::max(max_change, change);
      if (change > kChangedThreshold) changed[static_cast<size_t>(f)] = 1;
    }
    report.max_change_per_joint.emplace_back(spec.name, max_change);
  }
  report.frames_changed = 0;
  for (std::uint8_t c : changed) report.frames_changed += c;
}

}  // namespace

Motion filterMmmMotion(const Motion& mmm, const FilterOptions& options, FilterReport* report) {
  if (!mmm.layout) throw std::invalid_argument("filterMmmMotion: the motion has no layout");
  checkOptions(options);
  FilterReport rep;
  rep.frames = mmm.frameCount();
  rep.order = options.order;
  rep.cutoff_hz = options.cutoff_hz;
  if (options.cutoff_hz == 0) {
    rep.sample_rate_hz = timingOf(mmm).rate_hz;
    for (const JointSpec& spec : mmm.layout->joints()) rep.max_change_per_joint.emplace_back(spec.name, 0.0);
    if (report) *report = std::move(rep);
    return mmm;
  }
  const double rate_hz = checkTiming(mmm, options.order);
  if (options.cutoff_hz >= 0.5 * rate_hz)
    throw UsageError(fmt::format("capture filter: cutoff {} Hz is at or above the Nyquist frequency {} Hz of this {} Hz motion",
                                 options.cutoff_hz, 0.5 * rate_hz, rate_hz));
  checkFinite(mmm);
  const detail::SosFilter filter = detail::designZeroPhaseLowpass(options.order, options.cutoff_hz, rate_hz);

  int columns = 0;
  const std::vector<JointPlan> plan = planColumns(*mmm.layout, &columns);
  const int n = mmm.frameCount();
  Eigen::MatrixXd work(n, columns);  // column-major: one channel is one contiguous column
  fillColumns(mmm, plan, work);
  const Eigen::MatrixXd before = work;
  std::vector<double> scratch;
  for (int c = 0; c < columns; ++c) detail::filtfiltInPlace(filter, work.col(c).data(), n, scratch);

  Motion out = mmm;
  writeBack(mmm, plan, before, work, out, rep);
  rep.applied = true;
  rep.sample_rate_hz = rate_hz;
  rep.pad_frames = filter.padFor(n);
  if (report) *report = std::move(rep);
  return out;
}

}  // namespace mmmsim::adapt

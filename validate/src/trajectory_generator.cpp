#include "mmmsim/validate/trajectory_generator.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mmmsim/core/min_jerk.hpp"
#include "mmmsim/validate/collision_probe.hpp"
#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {
namespace {

double uniform(std::mt19937_64& rng, double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); }
int uniformInt(std::mt19937_64& rng, int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng); }

/// The robot's joint bindings (one frame is enough to bind).
Trajectory bindings(const Robot& robot) {
  Motion one(robot.layout, 1);
  Trajectory t = bindTrajectory(robot.model, one);
  t.q.resize(0, t.jointCount());
  t.timestamps_ms.clear();
  return t;
}

/// Where the generator's keyframes may lie, per joint (model units): inside the range by the
/// interior fraction, and within the joint's free excursion around the home pose (the zero pose
/// moved into the range): how far the joint alone can move from home before the robot comes
/// closer than the clearance, scanned in 0.01 steps up to excursion_rad each way and kept at
/// 80 %. So joints that cannot move without a collision (coarse collision geometry) stay still.
struct SamplingBox {
  Eigen::VectorXd home, lo, hi;
};

SamplingBox samplingBox(const Trajectory& t, const Limits& limits, const GeneratorOptions& o, CollisionProbe& probe) {
  const int n = t.jointCount();
  SamplingBox box{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  Eigen::VectorXd inner_lo(n), inner_hi(n);
  for (int j = 0; j < n; ++j) {
    const JointLimit& l = limits.joint[j];
    inner_lo[j] = -o.excursion_rad, inner_hi[j] = o.excursion_rad;
    if (std::isfinite(l.lo) && std::isfinite(l.hi)) {
      inner_lo[j] = l.lo + o.interior * (l.hi - l.lo);
      inner_hi[j] = l.hi - o.interior * (l.hi - l.lo);
    }
    box.home[j] = std::clamp(0.0, inner_lo[j], inner_hi[j]);
  }
  if (probe.pose(box.home.data()) != 0) throw std::runtime_error("trajectory generator: the home pose is not collision-free");
  for (int j = 0; j < n; ++j) {
    double reach[2] = {0, 0};
    for (int side = 0; side < 2; ++side) {
      const double dir = side == 0 ? -1.0 : 1.0;
      Eigen::VectorXd q = box.home;
      for (double e = 0.01; e <= o.excursion_rad + 1e-12; e += 0.01) {
        q[j] = box.home[j] + dir * e;
        if (q[j] < inner_lo[j] || q[j] > inner_hi[j] || probe.pose(q.data()) != 0) break;
        reach[side] = e;
      }
    }
    box.lo[j] = box.home[j] - 0.8 * reach[0];
    box.hi[j] = box.home[j] + 0.8 * reach[1];
  }
  return box;
}

CheckResult verify(const Robot& robot, const Trajectory& t, const Limits& limits, double clearance_mm) {
  CheckOptions options;
  options.clearance_mm = clearance_mm;
  const CheckInput in{robot.model.get(), &t, &limits, &options};
  return check(in);
}

Motion toMotion(const Robot& robot, const Trajectory& t) {
  Motion m(robot.layout, t.frameCount());
  m.timestamps_ms = t.timestamps_ms;
  for (int j = 0; j < t.jointCount(); ++j) m.frames.col(j) = t.q.col(j) * (t.joints[j].translation ? 1000.0 : 1.0);
  return m;
}

std::vector<int> limitedJoints(const Limits& limits) {
  std::vector<int> out;
  for (size_t j = 0; j < limits.joint.size(); ++j)
    if (std::isfinite(limits.joint[j].lo) && std::isfinite(limits.joint[j].hi) && limits.joint[j].hi > limits.joint[j].lo)
      out.push_back(static_cast<int>(j));
  return out;
}

/// A window of up to four consecutive limited joints (in qpos order usually one limb).
std::vector<int> randomWindow(const std::vector<int>& limited, std::mt19937_64& rng) {
  const int start = uniformInt(rng, 0, static_cast<int>(limited.size()) - 1);
  std::vector<int> w;
  for (int i = start; i < static_cast<int>(limited.size()) && w.size() < 4; ++i) w.push_back(limited[i]);
  return w;
}

}  // namespace

const char* injectionName(InjectionKind kind) {
  switch (kind) {
    case InjectionKind::JointLimit: return "joint limit";
    case InjectionKind::Velocity: return "velocity";
    case InjectionKind::Acceleration: return "acceleration";
    case InjectionKind::Jump: return "jump";
    case InjectionKind::CollisionAtFrame: return "collision at a frame";
    case InjectionKind::CollisionBetweenFrames: return "collision between two frames";
    case InjectionKind::NonFinite: return "NaN";
    case InjectionKind::Timestamp: return "bad timestamp";
  }
  return "?";
}

std::string Injection::describe() const {
  return std::string(injectionName(kind)) + " → " + std::string(codeName(code)) + " on frames " + std::to_string(frame_first) + "–" +
         std::to_string(frame_last) + (joint >= 0 ? ", column " + std::to_string(joint) : "");
}

struct TrajectoryGenerator::State {
  Trajectory bound;
  CollisionProbe probe;
  CollisionProbe probe_half_mm;  // "clear" for injected poses: at least 0.5 mm apart
  SamplingBox box;
  State(const Robot& robot, const Limits& limits, const GeneratorOptions& o)
      : bound(bindings(robot)), probe(*robot.model.get(), bound.joints, o.clearance_mm),
        probe_half_mm(*robot.model.get(), bound.joints, 0.5), box(samplingBox(bound, limits, o, probe)) {}
};

TrajectoryGenerator::TrajectoryGenerator(const Robot& robot, const Limits& limits, const GeneratorOptions& options)
    : robot_(robot), limits_(limits), options_(options), state_(std::make_unique<State>(robot, limits, options)) {}

TrajectoryGenerator::~TrajectoryGenerator() = default;

Motion TrajectoryGenerator::clean(std::mt19937_64& rng) {
  const Robot& robot = robot_;
  const Limits& limits = limits_;
  const GeneratorOptions& o = options_;
  Trajectory t = state_->bound;
  const int n = t.jointCount();
  CollisionProbe& probe = state_->probe;
  const SamplingBox& box = state_->box;
  const double dt_s = 1.0 / o.rate_hz;
  for (int attempt = 0; attempt < o.max_attempts; ++attempt) {
    last_rejections_ = attempt;
    // Keyframes, each clear on its own (cheap rejection before the whole motion is checked).
    std::vector<Eigen::VectorXd> keys;
    for (int k = 0; k <= o.segments; ++k) {
      Eigen::VectorXd q(n);
      for (int tries = 0;; ++tries) {
        for (int j = 0; j < n; ++j) q[j] = box.hi[j] > box.lo[j] ? uniform(rng, box.lo[j], box.hi[j]) : box.home[j];
        if (probe.pose(q.data()) == 0) break;
        if (tries > 10000) throw std::runtime_error("trajectory generator: no collision-free keyframe in 10000 samples");
      }
      keys.push_back(q);
    }
    // Segment durations from the peak velocity (1.875 Δq/T) and acceleration (5.774 Δq/T²),
    // rounded up to whole frames so every keyframe is a sample.
    std::vector<Keyframe> keyframes{{0.0, keys[0]}};
    long frame = 0;
    for (int s = 0; s < o.segments; ++s) {
      double T = o.min_segment_s;
      for (int j = 0; j < n; ++j) {
        const double dq = std::abs(keys[s + 1][j] - keys[s][j]);
        const JointLimit& l = limits.joint[j];
        if (std::isfinite(l.velocity)) T = std::max(T, 1.875 * dq / (o.speed_fraction * l.velocity));
        if (std::isfinite(l.acceleration)) T = std::max(T, std::sqrt(5.7735 * dq / (o.accel_fraction * l.acceleration)));
      }
      frame += std::lround(std::ceil(T / dt_s));
      keyframes.push_back({frame * 1000.0 / o.rate_hz, keys[s + 1]});
    }
    std::vector<double> times_ms(static_cast<size_t>(frame + 1));
    for (long k = 0; k <= frame; ++k) times_ms[static_cast<size_t>(k)] = k * 1000.0 / o.rate_hz;
    // Synthesized in model units (m, rad): the synthesis is linear per component.
    const Motion model_units = synthesizeMinJerk(robot.layout, keyframes, times_ms);
    t.q = model_units.frames;
    t.timestamps_ms = model_units.timestamps_ms;
    if (verify(robot, t, limits, o.clearance_mm).pass) return toMotion(robot, t);
  }
  throw std::runtime_error("trajectory generator: no clean trajectory in " + std::to_string(o.max_attempts) + " attempts");
}

Injection TrajectoryGenerator::inject(Motion& motion, InjectionKind kind, std::mt19937_64& rng) {
  const Robot& robot = robot_;
  const Limits& limits = limits_;
  Trajectory t = bindTrajectory(robot.model, motion);
  const int frames = t.frameCount(), n = t.jointCount();
  if (frames < 12) throw std::runtime_error("injectViolation: needs at least 12 frames");
  Injection inj;
  inj.kind = kind;
  const int f = uniformInt(rng, 3, frames - 9);
  inj.frame_first = inj.frame_last = f;
  const double dt_s = (t.timestamps_ms[f + 1] - t.timestamps_ms[f]) * 1e-3;
  const std::vector<int> limited = limitedJoints(limits);
  auto pick = [&](auto&& ok) {
    std::vector<int> c;
    for (int j = 0; j < n; ++j)
      if (ok(j)) c.push_back(j);
    if (c.empty()) throw std::runtime_error(std::string("injectViolation: no joint suits ") + injectionName(kind));
    return c[uniformInt(rng, 0, static_cast<int>(c.size()) - 1)];
  };
  // Direction towards the farther bound (so offsets stay inside the range).
  auto inward = [&](int j, int k) {
    const JointLimit& l = limits.joint[j];
    if (!std::isfinite(l.lo) || !std::isfinite(l.hi)) return uniform(rng, 0, 1) < 0.5 ? -1.0 : 1.0;
    return (l.hi - t.q(k, j)) > (t.q(k, j) - l.lo) ? 1.0 : -1.0;
  };
  switch (kind) {
    case InjectionKind::JointLimit: {
      const int j = limited.at(uniformInt(rng, 0, static_cast<int>(limited.size()) - 1));
      const bool up = uniform(rng, 0, 1) < 0.5;
      t.q(f, j) = up ? limits.joint[j].hi + 0.02 : limits.joint[j].lo - 0.02;
      inj.code = ReasonCode::JointLimit;
      inj.joint = j;
      break;
    }
    case InjectionKind::Velocity: {
      const int j = pick([&](int j) { return std::isfinite(limits.joint[j].velocity); });
      const double step = 3 * limits.joint[j].velocity * dt_s * inward(j, f);
      for (int k = f + 1; k < frames; ++k) t.q(k, j) += step;
      inj.code = ReasonCode::VelocityLimit;
      inj.joint = j;
      inj.frame_last = f + 1;
      break;
    }
    case InjectionKind::Acceleration: {
      const int j = pick([&](int j) { return std::isfinite(limits.joint[j].acceleration); });
      const double dv = 3 * limits.joint[j].acceleration * dt_s * inward(j, f);
      const int ramp = 6;  // the velocity change is undone 6 frames later: a separate finding
      for (int k = f + 1; k < frames; ++k) t.q(k, j) += dv * dt_s * std::min(k - f, ramp);
      inj.code = ReasonCode::AccelerationLimit;
      inj.joint = j;
      break;
    }
    case InjectionKind::Jump: {
      const int j = pick([&](int j) {
        const JointLimit& l = limits.joint[j];
        return !std::isfinite(l.lo) || (l.hi - l.lo) >= 2.0;
      });
      t.q(f, j) += 0.6 * inward(j, f);
      inj.code = ReasonCode::Jump;
      inj.joint = j;
      inj.frame_first = f - 1;
      inj.frame_last = f + 1;
      break;
    }
    case InjectionKind::CollisionAtFrame:
    case InjectionKind::CollisionBetweenFrames: {
      CollisionProbe& probe = state_->probe_half_mm;
      Eigen::VectorXd q(n);
      bool done = false;
      for (int tries = 0; tries < 20000 && !done; ++tries) {
        const std::vector<int> window = randomWindow(limited, rng);
        q = t.q.row(f).transpose();
        for (int j : window) q[j] = uniform(rng, limits.joint[j].lo + 0.01, limits.joint[j].hi - 0.01);
        if (probe.pose(q.data()) == 0 || probe.minDistance() > -0.005) continue;  // want ≥ 5 mm penetration
        if (kind == InjectionKind::CollisionAtFrame) {
          t.q.row(f) = q.transpose();
          done = true;
          break;
        }
        // Walk out of the collision both ways along a random direction in the window's joints:
        // A = C − a·d and B = C + b·d, the first clear poses each way (inside the ranges).
        Eigen::VectorXd d = Eigen::VectorXd::Zero(n);
        for (int j : window) d[j] = uniform(rng, -1, 1);
        if (d.norm() < 1e-6) continue;
        d /= d.norm();
        auto walk = [&](double dir, Eigen::VectorXd& out) {
          for (double s = 0.02; s < 2.0; s += 0.02) {
            out = q + dir * s * d;
            for (int j : window)
              if (out[j] < limits.joint[j].lo + 0.01 || out[j] > limits.joint[j].hi - 0.01) return false;
            if (probe.pose(out.data()) == 0) return true;
          }
          return false;
        };
        Eigen::VectorXd a(n), b(n);
        if (!walk(-1, a) || !walk(1, b)) continue;
        t.q.row(f) = a.transpose();
        t.q.row(f + 1) = b.transpose();
        done = true;
      }
      if (!done) throw std::runtime_error(std::string("injectViolation: no pose found for ") + injectionName(kind));
      inj.code = ReasonCode::SelfCollision;
      if (kind == InjectionKind::CollisionBetweenFrames) inj.frame_last = f + 1;
      break;
    }
    case InjectionKind::NonFinite: {
      inj.joint = uniformInt(rng, 0, n - 1);
      t.q(f, inj.joint) = std::numeric_limits<double>::quiet_NaN();
      inj.code = ReasonCode::NonFinite;
      break;
    }
    case InjectionKind::Timestamp: {
      const int which = uniformInt(rng, 0, 2);
      const double step_ms = t.timestamps_ms[f] - t.timestamps_ms[f - 1];
      if (which == 0) t.timestamps_ms[f] = t.timestamps_ms[f - 1];                     // repeated
      else if (which == 1) t.timestamps_ms[f] = t.timestamps_ms[f - 1] - 0.5 * step_ms;  // decreasing
      else t.timestamps_ms[f] += 0.3 * step_ms;                                          // irregular
      inj.code = ReasonCode::Timestamp;
      break;
    }
  }
  motion = toMotion(robot, t);
  return inj;
}

bool injectionFound(const Injection& inj, const CheckResult& result, std::string* why) {
  bool found = false;
  for (const Violation& v : result.violations) {
    if (v.code != inj.code) continue;
    const bool covers = v.frame_first <= inj.frame_first && v.frame_last >= inj.frame_last;
    const bool tight = v.frame_first >= inj.frame_first - 1 && v.frame_last <= inj.frame_last + 1;
    if (covers && tight) found = true;
  }
  if (!found) {
    if (why) *why = "no " + std::string(codeName(inj.code)) + " covering frames " + std::to_string(inj.frame_first) + "–" +
                    std::to_string(inj.frame_last) + " (within one frame)";
    return false;
  }
  if (inj.kind == InjectionKind::CollisionBetweenFrames)
    for (const Violation& v : result.violations)
      if (v.code == ReasonCode::SelfCollision && !v.between_frames) {
        if (why) *why = "a SELF_COLLISION at a frame (" + std::to_string(v.frame_first) + "–" + std::to_string(v.frame_last) + ")";
        return false;
      }
  return true;
}

}  // namespace mmmsim::validate

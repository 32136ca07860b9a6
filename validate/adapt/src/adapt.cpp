// The adapt pipeline (see adapt.hpp): filter → f2 → constrained retargeting → timing → re-check,
// with bounded repair rounds driven by what the unchanged checker still finds.
#include "mmmsim/validate/adapt/adapt.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/validate/collision_probe.hpp"
#include "mmmsim/validate/report.hpp"
#include "mmmsim/validate/adapt/robot_setup.hpp"
#include "adapt_steps.hpp"

namespace mmmsim::adapt {
namespace {

/// Marks the path frames behind output frames [first, last] (and `pad` on each side) for another
/// solve with a larger buffer.
void forcePathFrames(const std::vector<double>& path_s, int first, int last, int pad, double buffer_m, std::vector<char>& force,
                     std::vector<double>& buffer, int& forced) {
  const int path_frames = static_cast<int>(force.size());
  const int out_frames = static_cast<int>(path_s.size());
  first = std::clamp(first, 0, out_frames - 1);
  last = std::clamp(last + 1, 0, out_frames - 1);  // a between-frames finding lies up to the next frame
  const int lo = std::max(0, static_cast<int>(std::floor(path_s[static_cast<size_t>(first)])) - pad);
  const int hi = std::min(path_frames - 1, static_cast<int>(std::ceil(path_s[static_cast<size_t>(last)])) + pad);
  for (int k = lo; k <= hi; ++k) {
    if (!force[static_cast<size_t>(k)]) ++forced;
    force[static_cast<size_t>(k)] = 1;
    buffer[static_cast<size_t>(k)] = std::max(buffer[static_cast<size_t>(k)], buffer_m);
  }
}

/// Smallest self-distance per frame [mm], +∞ when no checked pair is within kTimelineHorizon_mm.
std::vector<double> clearanceTimeline(const validate::Robot& robot, const validate::Trajectory& t) {
  constexpr double kTimelineHorizon_mm = 100.0;
  validate::CollisionProbe probe(*robot.model.get(), t.joints, kTimelineHorizon_mm);
  std::vector<double> out(static_cast<size_t>(t.frameCount()));
  for (int k = 0; k < t.frameCount(); ++k) {
    probe.pose(&t.q(k, 0));
    out[static_cast<size_t>(k)] = probe.minDistance() * 1000.0;
  }
  return out;
}

}  // namespace

AdaptResult adaptMotion(const Motion& mmm, const std::shared_ptr<const validate::Robot>& robot, const AdaptOptions& options) {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name()) throw InputError("adapt takes an MMM motion (layout mmm)");
  if (mmm.frameCount() < 1) throw InputError("the motion has no frame");
  if (robot && robot->definition && !hasClosedFormConverter(*robot)) return adaptOnDefinition(mmm, robot, options);
  const RobotSetup setup = robotSetup(robot);
  AdaptResult out;

  // The input's own verdict: f2 of the unfiltered motion, as `check --from mmm` sees it.
  const auto t_check = Clock::now();
  out.f2_raw = setup.f2->convert(mmm);
  out.input_check = validate::checkOnRobot(robot, out.f2_raw, options.check);
  out.seconds_check += secondsSince(t_check);

  // 1. Filter.
  const auto t_filter = Clock::now();
  const Motion filtered = filterMmmMotion(mmm, options.filter, &out.filter);
  out.seconds_filter = secondsSince(t_filter);

  // 2. f2 of the filtered motion, bound to the model (MuJoCo units), limits and bounds.
  const Motion f2_filtered = options.filter.cutoff_hz > 0 ? setup.f2->convert(filtered) : out.f2_raw;
  const validate::Trajectory reference = validate::bindTrajectory(robot->model, f2_filtered);
  const validate::Limits limits = validate::robotLimitsFor(*robot, reference, options.check);
  const PlanningBounds bounds = planningBounds(reference, limits, options.check.options);
  RetargetOptions retarget_options = options.retarget_options;
  retarget_options.clearance_m = options.check.options.clearance_mm * 1e-3;
  ConstrainedRetarget retarget(retargetSetup(setup, reference, bounds), retarget_options);

  const int frames = reference.frameCount();
  std::vector<double> buffer(static_cast<size_t>(frames), retarget_options.buffer_m);
  std::vector<char> force(static_cast<size_t>(frames), 0);
  out.path_frame_solved.assign(static_cast<size_t>(frames), 0);
  std::vector<char> infeasible(static_cast<size_t>(frames), 0);
  double limit_fraction = options.timing == TimingMode::Stretch ? options.retime.limit_fraction : options.smooth.limit_fraction;
  FrameMatrix path = reference.q;
  std::vector<double> path_s;

  std::string timing_failure;
  for (int round = 0; round < std::max(1, options.max_rounds); ++round) {
    // 2. Retargeting.
    const auto t_retarget = Clock::now();
    if (options.retarget) {
      path = retargetPath(retarget, reference.q, buffer, force, &out.retarget);
      std::fill(infeasible.begin(), infeasible.end(), 0);
      for (int k : out.retarget.infeasible_frames) infeasible[static_cast<size_t>(k)] = 1;
      for (int k = 0; k < frames; ++k) out.path_frame_solved[static_cast<size_t>(k)] |= out.retarget.solved[static_cast<size_t>(k)];
    }
    out.seconds_retarget += secondsSince(t_retarget);

    // 3. Timing.
    const auto t_timing = Clock::now();
    TimedOutput timed;
    try {
      timed = timePath(path, reference.timestamps_ms, bounds, bounds.rates, options, limit_fraction, out);
    } catch (const std::runtime_error& e) {  // no plan meets the limits: reported, nothing written
      out.seconds_timing += secondsSince(t_timing);
      timing_failure = e.what();
      break;
    }
    path_s = std::move(timed.path_s);
    out.seconds_timing += secondsSince(t_timing);

    // 4. Re-check with the same settings.
    const auto t_recheck = Clock::now();
    out.output = toMotion(reference, robot->layout, timed.q, timed.t_ms);
    out.output_check = validate::checkOnRobot(robot, out.output, options.check);
    out.seconds_check += secondsSince(t_recheck);
    if (options.timing == TimingMode::Keep) path = timed.q;

    AdaptRound r;
    r.pass = out.output_check.result.pass;
    r.count_per_code = out.output_check.result.count_per_code;
    r.limit_fraction = limit_fraction;
    if (r.pass) {
      out.rounds.push_back(r);
      break;
    }
    bool timing_missed = false;
    for (const validate::Violation& v : out.output_check.result.violations) {
      switch (v.code) {
        case validate::ReasonCode::SelfCollision:
        case validate::ReasonCode::JointLimit: {
          const int p0 = std::clamp(static_cast<int>(std::floor(path_s[static_cast<size_t>(std::clamp(v.frame_first, 0, static_cast<int>(path_s.size()) - 1))])), 0, frames - 1);
          const double grown = std::min(options.max_buffer_m, std::max(2.0 * buffer[static_cast<size_t>(p0)], retarget_options.buffer_m + 0.002));
          forcePathFrames(path_s, v.frame_first, v.frame_last, 2, grown, force, buffer, r.frames_forced);
          break;
        }
        case validate::ReasonCode::VelocityLimit:
        case validate::ReasonCode::AccelerationLimit:
        case validate::ReasonCode::Jump: timing_missed = true; break;
        default: break;  // NONFINITE, TIMESTAMP, START_STATE, CHECK_ERROR: nothing a round can change
      }
    }
    if (timing_missed) limit_fraction *= 0.85;
    r.max_buffer_m = *std::max_element(buffer.begin(), buffer.end());
    out.rounds.push_back(r);
    if (!options.retarget && !timing_missed) break;
  }
  out.pass = timing_failure.empty() && out.output_check.result.pass;
  out.path = toMotion(reference, robot->layout, path, reference.timestamps_ms);
  if (!timing_failure.empty()) {
    Unresolved u;
    u.code = validate::codeName(options.timing == TimingMode::Stretch ? validate::ReasonCode::AccelerationLimit : validate::ReasonCode::VelocityLimit);
    u.subject = "timing";
    u.message = "timing (" + std::string(options.timing == TimingMode::Stretch ? "stretch" : "keep") + "): " + timing_failure;
    out.unresolved.push_back(u);
  } else if (!out.pass) {
    const validate::CheckInput in = out.output_check.input();
    for (const validate::Violation& v : out.output_check.result.violations) out.unresolved.push_back(describeUnresolved(v, in, infeasible, path_s));
  }

  // Deviation of the adapted geometry from the pure f2 result.
  const validate::Trajectory raw = validate::bindTrajectory(robot->model, out.f2_raw);
  measureDeviation(setup, reference, raw.q, path, out);
  out.clearance_f2_mm = clearanceTimeline(*robot, raw);
  out.clearance_out_mm = clearanceTimeline(*robot, out.output_check.trajectory);
  return out;
}

}  // namespace mmmsim::adapt

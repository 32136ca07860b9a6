// adapt for a robot given by a definition (G1): filter → generic retargeting (segment
// orientations, scaled landmarks, stance feet pinned, soles above the floor, balance) → timing →
// re-check with the unchanged checker. A round whose check finds a dynamics or rate finding plans
// the next one slower; geometry findings (ground, self-collision, limits) are the retargeting's and
// no later stage can repair them, so they end the rounds and are reported.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "adapt_steps.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/validate/adapt/adapt.hpp"
#include "mmmsim/validate/adapt/adapt_report.hpp"
#include "mmmsim/validate/adapt/robot_setup.hpp"
#include "mmmsim/validate/foot_skating_check.hpp"
#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim::adapt {
namespace {

/// Findings a slower plan can remove: rates, jumps and (with --dynamics) torques and balance,
/// whose inertial part scales with 1/stretch² (a static imbalance stays: the rounds run out).
bool slowerHelps(validate::ReasonCode code) {
  switch (code) {
    case validate::ReasonCode::VelocityLimit:
    case validate::ReasonCode::AccelerationLimit:
    case validate::ReasonCode::Jump:
    case validate::ReasonCode::TorqueLimit:
    case validate::ReasonCode::Balance: return true;
    default: return false;
  }
}

/// Per column the largest |velocity| and |acceleration| of `q` on its time grid (the checker's
/// finite differences), MuJoCo units per s and s².
RateLimits peakRates(const FrameMatrix& q, const std::vector<double>& t_ms) {
  const int n = static_cast<int>(q.cols());
  RateLimits peak{Eigen::VectorXd::Zero(n), Eigen::VectorXd::Zero(n)};
  for (int k = 1; k < q.rows(); ++k) {
    const double dt1 = (t_ms[static_cast<size_t>(k)] - t_ms[static_cast<size_t>(k - 1)]) * 1e-3;
    if (!(dt1 > 0)) continue;
    for (int j = 0; j < n; ++j) {
      const double v1 = (q(k, j) - q(k - 1, j)) / dt1;
      peak.velocity[j] = std::max(peak.velocity[j], std::abs(v1));
      if (k < 2) continue;
      const double dt0 = (t_ms[static_cast<size_t>(k - 1)] - t_ms[static_cast<size_t>(k - 2)]) * 1e-3;
      if (!(dt0 > 0)) continue;
      const double v0 = (q(k - 1, j) - q(k - 2, j)) / dt0;
      peak.acceleration[j] = std::max(peak.acceleration[j], std::abs(v1 - v0) / (0.5 * (dt0 + dt1)));
    }
  }
  return peak;
}

/// The robot's rate limits with every column also capped at `fraction` of the input path's peak
/// acceleration (and √fraction of its peak velocity): a uniform slow-down by about 1/√fraction
/// where the path is fastest, expressed as limits so that the time-optimal stage keeps the rest.
RateLimits cappedRates(const RateLimits& robot, const RateLimits& peak, double fraction) {
  constexpr double kFloor = 1e-3;  // a column that does not move: any positive limit holds
  RateLimits r = robot;
  for (int j = 0; j < r.velocity.size(); ++j) {
    r.velocity[j] = std::min(r.velocity[j], std::max(kFloor, std::sqrt(fraction) * peak.velocity[j]));
    r.acceleration[j] = std::min(r.acceleration[j], std::max(kFloor, fraction * peak.acceleration[j]));
  }
  return r;
}

/// The capture filter once more, on the robot path: the per-frame solves leave millimetre and
/// milliradian steps where a penalty switches on or a solve stops at its iteration limit, and at
/// 100 Hz a 2 mm step is an acceleration of 20 m/s² — what the dynamics checks then see. The same
/// zero-phase low-pass per column (constants stay constant, so pinned feet stay pinned; it
/// keeps the end values).
void smoothPath(validate::Trajectory& t, const FilterOptions& filter, const PlanningBounds& bounds) {
  if (!(filter.cutoff_hz > 0) || t.frameCount() < 3 * (filter.order + 1) + 1) return;
  const double rate_hz = 1000.0 / medianStepMs(t.timestamps_ms);
  if (!(filter.cutoff_hz < 0.5 * rate_hz)) return;
  std::vector<double> column(static_cast<size_t>(t.frameCount()));
  for (int j = 0; j < t.q.cols(); ++j) {
    for (int k = 0; k < t.frameCount(); ++k) column[static_cast<size_t>(k)] = t.q(k, j);
    const std::vector<double> smooth = filtfilt(column, rate_hz, filter.cutoff_hz, filter.order);
    // a low-pass overshoots a little where the path runs along a bound: back inside it
    for (int k = 0; k < t.frameCount(); ++k) t.q(k, j) = std::clamp(smooth[static_cast<size_t>(k)], bounds.lower[j], bounds.upper[j]);
  }
}

/// A timing of the uniformly slowed path (`slow_path_s`: per slowed frame, its place on the path)
/// expressed against the path itself: per output frame its place on the path, and the report's
/// stretch and per-segment stretch against the path's own duration (`path_t_ms`).
void composeSlowdown(const std::vector<double>& slow_path_s, const std::vector<double>& path_t_ms, double segment_s, TimedOutput& timed,
                     RetimeReport& report) {
  const int last = static_cast<int>(slow_path_s.size()) - 1;
  for (double& s : timed.path_s) {
    const int k = std::clamp(static_cast<int>(std::floor(s)), 0, std::max(0, last - 1));
    const double u = std::clamp(s - k, 0.0, 1.0);
    s = last > 0 ? slow_path_s[static_cast<size_t>(k)] + u * (slow_path_s[static_cast<size_t>(k + 1)] - slow_path_s[static_cast<size_t>(k)]) : 0.0;
  }
  const double h_s = medianStepMs(timed.t_ms) * 1e-3;
  report.retimed = true;
  report.input_frames = static_cast<int>(path_t_ms.size());
  report.input_duration_s = (path_t_ms.back() - path_t_ms.front()) * 1e-3;
  report.output_frames = static_cast<int>(timed.t_ms.size());
  report.output_duration_s = (timed.t_ms.back() - timed.t_ms.front()) * 1e-3;
  report.stretch = report.input_duration_s > 0 ? report.output_duration_s / report.input_duration_s : 1.0;
  // per segment of path time: the output time spent in it (one frame period per output frame)
  const int segments = std::max(1, static_cast<int>(std::ceil(report.input_duration_s / segment_s - 1e-9)));
  std::vector<double> spent_s(static_cast<size_t>(segments), 0.0);
  for (const double s : timed.path_s) {
    const int k = std::clamp(static_cast<int>(std::floor(s)), 0, static_cast<int>(path_t_ms.size()) - 2);
    const double t_ms = path_t_ms[static_cast<size_t>(k)] + (s - k) * (path_t_ms[static_cast<size_t>(k + 1)] - path_t_ms[static_cast<size_t>(k)]);
    spent_s[static_cast<size_t>(std::clamp(static_cast<int>((t_ms - path_t_ms.front()) * 1e-3 / segment_s), 0, segments - 1))] += h_s;
  }
  report.segment_stretch.assign(static_cast<size_t>(segments), 1.0);
  for (int g = 0; g < segments; ++g) {
    const double length_s = std::min(report.input_duration_s, (g + 1) * segment_s) - g * segment_s;
    if (length_s > 0) report.segment_stretch[static_cast<size_t>(g)] = spent_s[static_cast<size_t>(g)] / length_s;
  }
}

/// out.score and the frame with the largest error: `path` against the MMM motion, per segment.
void scorePath(const converters::RobotRetarget& retarget, const Motion& mmm, const Motion& path, const mjModel& model, AdaptResult& out) {
  const std::vector<std::vector<double>> errors_deg = retarget.segmentErrorsDeg(mmm, path);
  out.score.clear();
  out.largest_deviation_deg = 0;
  out.frame_largest_deviation = -1;
  for (size_t s = 0; s < retarget.segments().size(); ++s) {
    const converters::AlignedSegment& a = retarget.segments()[s];
    out.score.push_back({a.name, mj_id2name(&model, mjOBJ_BODY, a.robot_body), validate::summarize(errors_deg[s])});
    for (size_t k = 0; k < errors_deg[s].size(); ++k)
      if (errors_deg[s][k] > out.largest_deviation_deg) out.largest_deviation_deg = errors_deg[s][k], out.frame_largest_deviation = static_cast<int>(k);
  }
}

std::vector<FootFigures> footFigures(const validate::RobotCheck& check) {
  std::vector<FootFigures> out;
  const validate::GroundSetup* ground = check.robot->ground ? &*check.robot->ground : nullptr;
  if (!ground || check.trajectory.frameCount() == 0) return out;
  const validate::GroundTrack track = validate::trackGround(*check.robot->model.get(), check.trajectory, *ground);
  const double stance_m = ground->thresholds.stance_height_mm * 1e-3;
  for (size_t f = 0; f < ground->feet.size(); ++f) {
    const auto h = track.foot_height_m.col(static_cast<int>(f));
    FootFigures fig;
    fig.foot = ground->feet[f].name;
    fig.lowest_mm = h.minCoeff() * 1e3;
    fig.highest_mm = h.maxCoeff() * 1e3;
    fig.stance_frames = static_cast<int>((h.array() <= stance_m).count());
    out.push_back(fig);
  }
  for (const validate::FootSlide& s : validate::footSlides(check.trajectory, *ground, track))
    out[static_cast<size_t>(s.foot)].stance_slip_max_mm = std::max(out[static_cast<size_t>(s.foot)].stance_slip_max_mm, s.farthest_m * 1e3);
  return out;
}

}  // namespace

AdaptResult adaptOnDefinition(const Motion& mmm, const std::shared_ptr<const validate::Robot>& robot, const AdaptOptions& options) {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name()) throw InputError("adapt takes an MMM motion (layout mmm)");
  if (mmm.frameCount() < 1) throw InputError("the motion has no frame");
  if (!robot || !robot->definition) throw UsageError("adapt: the robot has no definition and no MMM converter");
  AdaptResult out;
  out.converter = "generic retargeting";
  converters::RobotRetargetOptions retarget_options;
  if (options.robot_retarget) {
    retarget_options = *options.robot_retarget;
  } else {
    retarget_options = converters::retargetOptions(*robot->definition);
    retarget_options.balance.enabled = robot->definition->hasGround();  // a legged robot must stand: the checks ask for it
  }
  retarget_options.self_clearance_m = options.check.options.clearance_mm * 1e-3;  // plan against what the check asks
  retarget_options.self_buffer_m = options.retarget_options.buffer_m;             // --buffer
  const converters::RobotRetarget retarget(robot->model, robot->layout, *robot->definition, options.mmm_height_m, retarget_options);

  // The input's own verdict: the retargeting of the unfiltered motion, as `convert --to` gives it.
  auto t0 = Clock::now();
  converters::RobotRetargetReport raw_report;
  out.f2_raw = retarget.retarget(mmm, &raw_report);
  out.seconds_retarget += secondsSince(t0);
  t0 = Clock::now();
  out.input_check = validate::checkOnRobot(robot, out.f2_raw, options.check);
  out.seconds_check += secondsSince(t0);

  // 1. Filter; 2. retargeting of the filtered motion (the same retargeting: it holds the feet
  // and the floor itself, so there is no second, constrained pass as for ARMAR-III).
  t0 = Clock::now();
  const Motion filtered = filterMmmMotion(mmm, options.filter, &out.filter);
  out.seconds_filter = secondsSince(t0);
  t0 = Clock::now();
  if (out.filter.applied) {
    out.path = retarget.retarget(filtered, &out.robot_retarget);
  } else {
    out.path = out.f2_raw;
    out.robot_retarget = raw_report;
  }
  out.seconds_retarget += secondsSince(t0);
  out.path_frame_solved.assign(static_cast<size_t>(out.path.frameCount()), 1);

  // 3. Timing and 4. re-check, in rounds.
  validate::Trajectory reference = validate::bindTrajectory(robot->model, out.path);
  const validate::Limits limits = validate::robotLimitsFor(*robot, reference, options.check);
  const PlanningBounds bounds = planningBounds(reference, limits, options.check.options);
  // The path the timing gets: filtered once more, then (a legged robot) put back on its feet: the
  // low-pass lowers landing toes into the floor and lets stance feet drift (GROUND_PENETRATION,
  // FOOT_SKATING), which no slower timing repairs. The report's path and score are of it.
  const bool legged = robot->definition->hasGround();
  const auto settlePath = [&](const converters::RobotRetarget& with) {
    const Motion planned = out.path;
    smoothPath(reference, options.filter, bounds);
    out.path = toMotion(reference, robot->layout, reference.q, reference.timestamps_ms);
    if (legged) {
      out.path = with.settleContacts(out.path, planned, out.robot_retarget.stance, &out.settle);
      reference = validate::bindTrajectory(robot->model, out.path);
    }
    scorePath(retarget, mmm, out.path, *robot->model.get(), out);
  };
  settlePath(retarget);
  const RateLimits peak = peakRates(reference.q, reference.timestamps_ms);  // of the first path: the caps' scale
  const double limit_fraction = options.timing == TimingMode::Stretch ? options.retime.limit_fraction : options.smooth.limit_fraction;
  double cap = 0;      // 0: the robot's limits alone
  double stretch = 1;  // the dynamics rounds' uniform slow-down of the whole path
  std::vector<double> path_s;
  std::string timing_failure;
  for (int round = 0; round < std::max(1, options.max_rounds); ++round) {
    t0 = Clock::now();
    TimedOutput timed;
    try {
      const RateLimits rates = cap > 0 ? cappedRates(bounds.rates, peak, cap) : bounds.rates;
      if (stretch > 1) {
        const TimedPath slow = stretchUniformly(reference.q, reference.timestamps_ms, stretch);
        timed = timePath(slow.q, slow.timestamps_ms, bounds, rates, options, limit_fraction, out);
        composeSlowdown(slow.path_s, reference.timestamps_ms, options.retime.segment_s, timed, out.retime);
        out.retimed = true;
      } else {
        timed = timePath(reference.q, reference.timestamps_ms, bounds, rates, options, limit_fraction, out);
      }
    } catch (const std::runtime_error& e) {
      out.seconds_timing += secondsSince(t0);
      timing_failure = e.what();
      break;
    }
    out.seconds_timing += secondsSince(t0);
    path_s = std::move(timed.path_s);

    t0 = Clock::now();
    out.output = toMotion(reference, robot->layout, timed.q, timed.t_ms);
    out.output_check = validate::checkOnRobot(robot, out.output, options.check);
    out.seconds_check += secondsSince(t0);

    AdaptRound r;
    r.pass = out.output_check.result.pass;
    r.count_per_code = out.output_check.result.count_per_code;
    r.limit_fraction = cap > 0 ? cap : limit_fraction;
    r.max_buffer_m = retarget_options.self_buffer_m;
    r.dynamics_stretch = stretch;
    out.rounds.push_back(r);
    out.dynamics_acceleration_cap = cap;
    out.dynamics_stretch = stretch;
    if (r.pass) break;
    bool collides = false, unrepairable = false, rates_exceeded = false, dynamics_exceeded = false;
    for (const validate::Violation& v : out.output_check.result.violations) {
      if (v.code == validate::ReasonCode::SelfCollision) collides = true;
      else if (!slowerHelps(v.code)) unrepairable = true;
      else if (v.code == validate::ReasonCode::TorqueLimit || v.code == validate::ReasonCode::Balance) dynamics_exceeded = true;
      else rates_exceeded = true;
    }
    if (unrepairable) break;  // ground, limits, input: the rounds cannot change them
    if (collides) {
      // Plan the whole path again with twice the buffer (a pair the solve left at the buffer can
      // still touch between frames or after the timing's resampling).
      if (!(retarget_options.self_buffer_m * 2 <= options.max_buffer_m)) break;
      retarget_options.self_buffer_m *= 2;
      t0 = Clock::now();
      const converters::RobotRetarget again(robot->model, robot->layout, *robot->definition, options.mmm_height_m, retarget_options);
      out.path = again.retarget(out.filter.applied ? filtered : mmm, &out.robot_retarget);
      out.seconds_retarget += secondsSince(t0);
      reference = validate::bindTrajectory(robot->model, out.path);
      settlePath(again);
      continue;
    }
    // Torques and the centre of pressure: the whole path slower by the same factor (its shape, and
    // so the static balance the retargeting planned, unchanged; a time-optimal plan under capped
    // accelerations would brake and accelerate at the caps everywhere, each switch a CoP swing).
    // Keep mode cannot stretch: it caps like the rates.
    if (dynamics_exceeded && options.timing == TimingMode::Stretch) stretch *= options.dynamics_stretch;
    if (rates_exceeded || (dynamics_exceeded && options.timing != TimingMode::Stretch))
      cap = cap > 0 ? cap * options.dynamics_slowdown : options.dynamics_slowdown;
  }

  out.pass = timing_failure.empty() && out.output_check.result.pass;
  if (!timing_failure.empty()) {
    Unresolved u;
    u.code = validate::codeName(validate::ReasonCode::AccelerationLimit);
    u.subject = "timing";
    u.message = "timing (" + timingName(options.timing) + "): " + timing_failure;
    out.unresolved.push_back(u);
  } else if (!out.pass) {
    const validate::CheckInput in = out.output_check.input();
    for (const validate::Violation& v : out.output_check.result.violations) out.unresolved.push_back(describeUnresolved(v, in, {}, path_s));
  }
  if (out.output_check.robot) out.feet = footFigures(out.output_check);
  return out;
}

}  // namespace mmmsim::adapt

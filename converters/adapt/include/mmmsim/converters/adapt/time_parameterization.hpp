#pragma once
// Stage 3 of `mmmsim adapt`, mode `stretch`: re-time an adapted path so that the robot's velocity
// and acceleration limits hold, as the pre-flight checker measures them, never moving faster
// than the input. Time-optimal path parameterisation on a grid in the style of TOPP-RA (a
// backward pass computing the reachable sets of ṡ², a forward pass taking the largest admissible
// s̈), our own implementation. MuJoCo units (rad, m); timestamps in ms, durations in s.
#include <vector>

#include "mmmsim/converters/adapt/rate_limits.hpp"

namespace mmmsim::adapt {

struct RetimeOptions {
  double limit_fraction = 0.95;  ///< plan against this fraction of each limit (room for sampling), in (0, 1]
  double segment_s = 1.0;        ///< length of the input-time segments the stretch is reported for [s], > 0
  double max_step = 0.5;         ///< JUMP: largest |Δq| between output frames [rad or m]
  int max_attempts = 6;          ///< plans tried, the fraction ×0.9 after each one that fails the verification
  /// Grid steps per output frame period of plan time (the s grid is refined until no step takes
  /// longer): the plan's distance from the time optimum shrinks about linearly with it (3.4 % at 2,
  /// 2 % at 4, 1.3 % at 8 on the closed-form single-joint cases), its cost grows linearly.
  double grid_steps_per_frame = 2;
};

struct RetimeReport {
  bool retimed = false;                 ///< false: the input already met the limits and is returned unchanged
  double stretch = 1.0;                 ///< output duration / input duration
  std::vector<double> segment_stretch;  ///< per input segment of segment_s: output time spent / input time
  double input_duration_s = 0, output_duration_s = 0;
  int input_frames = 0, output_frames = 0;
  double limit_fraction_used = 0;       ///< the planning fraction of the accepted plan (0 when not retimed)
  int attempts = 0;                     ///< plans made (0 when not retimed)
  int grid_points = 0;                  ///< points of the accepted plan's s grid
};

struct TimedPath {
  PathMatrix q;                       ///< frames × joints, MuJoCo units
  std::vector<double> timestamps_ms;  ///< one per frame
  std::vector<double> path_s;         ///< per frame: where on the input path it lies (input frame index, fractional)
};

/// Stretch mode. If the input already meets the limits with the checker's definitions (strict, at
/// the full limits, JUMP at max_step) and its timestamps are regular (TIMESTAMP's 1 % rule), it is
/// returned unchanged (report.retimed = false, stretch 1). Otherwise the path through the samples
/// (s = frame index, a shape-preserving cubic per joint, see README) is re-timed time-optimally
/// under limit_fraction × the limits with the speed along the path never above the input's
/// (ṡ ≤ 1/dt of the input interval), starting and ending as fast as admissible (no forced rest),
/// then sampled at the input's median frame period from the input's first timestamp; the first and
/// last samples are the input's. Every output sample lies on the path, each joint between the two
/// input samples of its interval. The result is verified sample by sample with the checker's
/// definitions at the full limits; a failing plan is redone at 0.9 × the fraction, up to
/// max_attempts plans, then std::runtime_error. Bad arguments (sizes, non-increasing timestamps,
/// non-finite values, limits ≤ 0, options out of range): std::invalid_argument.
TimedPath retimeStretch(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                        const RetimeOptions& options, RetimeReport* report = nullptr);

/// The same path (the shape-preserving cubic through the samples, as retimeStretch) traversed
/// `factor` (≥ 1) times slower everywhere: sampled at the input's median frame period from its first
/// timestamp, the last sample the input's last (the factor rounded up so that it lands on a frame).
/// Velocities scale by 1/factor, accelerations, and so inertial torques, by 1/factor². Bad
/// arguments (as retimeStretch, factor < 1 or not finite): std::invalid_argument.
TimedPath stretchUniformly(const PathMatrix& q, const std::vector<double>& timestamps_ms, double factor);

}  // namespace mmmsim::adapt

#pragma once
// `mmmsim adapt`: from a human MMM motion to a robot trajectory that passes the pre-flight check
// with the same profile and thresholds, as close to the human motion as the robot allows.
//   1. capture-noise filter on the MMM motion (converters/adapt/capture_filter.hpp)
//   2. f2, then constrained retargeting of the frames that are not feasible (constrained_retarget.hpp)
//   3. timing: stretch (time-optimal re-timing) or keep (limit-aware smoother)
//   4. re-check with the unchanged checker (validate::checkOnRobot); frames the check still flags
//      are solved again with a larger buffer, limits the timing missed are planned more tightly,
//      for a bounded number of rounds.
// The result says whether the output passed; the caller writes it only then. Never a silently
// unsafe trajectory: the verdict is the checker's.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/converters/adapt/capture_filter.hpp"
#include "mmmsim/converters/adapt/constrained_retarget.hpp"
#include "mmmsim/converters/adapt/limit_smoother.hpp"
#include "mmmsim/converters/adapt/time_parameterization.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/converter_score.hpp"

namespace mmmsim::adapt {

enum class TimingMode { Stretch, Keep };

struct AdaptOptions {
  FilterOptions filter;            ///< cutoff_hz 0: off
  bool retarget = true;            ///< false: f2's output as is (for comparisons; the check will say)
  RetargetOptions retarget_options;  ///< clearance_m is set from check.options.clearance_mm
  TimingMode timing = TimingMode::Stretch;
  RetimeOptions retime;
  SmoothOptions smooth;
  int max_rounds = 10;             ///< re-check rounds before giving up (dynamics: ×√2 slower each, ×22.6 at the 10th)
  double max_buffer_m = 0.03;      ///< the largest planning buffer a round may ask for
  validate::RobotCheckSettings check;  ///< profile and thresholds: the same for planning and the final check
  // Robots given by a definition (G1; adapt_definition.cpp):
  double mmm_height_m = kDefaultBodyHeight_m;       ///< the MMM body height the motion was recorded with
  /// The generic retargeting (stage 2); empty: the definition's (converters::retargetOptions)
  /// with the balance correction on for robots with feet. The self-distance clearance and buffer
  /// are always the check's clearance and --buffer.
  std::optional<converters::RobotRetargetOptions> robot_retarget;
  /// Each round whose check finds TORQUE_LIMIT or BALANCE (stretch timing) slows the whole path
  /// uniformly by this factor more before the timing (inertial torques scale with 1/factor²: √2
  /// halves them per round, as the rate rounds halve the accelerations).
  double dynamics_stretch = 1.4142135623730951;
  /// Each round whose check finds a rate limit (VELOCITY, ACCELERATION, JUMP; in keep timing also
  /// the dynamics) plans the next one with the accelerations capped at this fraction of the path's
  /// peaks.
  double dynamics_slowdown = 0.5;
};

/// How far the adapted motion is from the pure f2 result (unfiltered input), per segment and hand.
struct SegmentDeviation {
  std::string segment;          ///< "torso", "upperarm_l", …
  std::string body;             ///< robot body
  validate::Summary deg;        ///< angle between the segment frames [deg], over the frames
};
struct HandDeviation {
  std::string hand;             ///< "hand_l" / "hand_r"
  validate::Summary mm;         ///< |p_adapted − p_f2| [mm]
  validate::Summary arm_fraction;  ///< the same / arm length
  double arm_length_mm = 0;
};

/// One re-check round: what the check found and what was changed for the next round.
struct AdaptRound {
  bool pass = false;
  std::array<int, validate::kReasonCodeCount> count_per_code{};
  int frames_forced = 0;           ///< path frames solved again
  double max_buffer_m = 0;         ///< largest buffer asked for
  double limit_fraction = 0;       ///< timing plan's fraction of the limits
  double dynamics_stretch = 1;     ///< the uniform slow-down before the timing (robots by definition)
};

/// Where a legged robot's feet were in the output (from the check's ground track), per foot.
struct FootFigures {
  std::string foot;                ///< the definition's name, "left" / "right"
  double lowest_mm = 0;            ///< lowest point of its geoms above the floor (negative: in it)
  double highest_mm = 0;
  double stance_slip_max_mm = 0;   ///< the largest slide of the foot in stance (validate::footSlides: what FOOT_SKATING measures)
  int stance_frames = 0;           ///< output frames with the foot at most the stance height above the floor
};

/// Something the rounds could not satisfy, in words and where.
struct Unresolved {
  std::string code;     ///< reason code
  std::string subject;  ///< joint or geom pair
  int frame_first = 0, frame_last = 0;  ///< output frames
  std::string message;  ///< e.g. "Hand_R_col / Head_col: clearance 0 mm not reached in frames 335–465 (−3.2 mm)"
};

struct AdaptResult {
  bool pass = false;               ///< the final check passed: the output may be written
  std::string converter = "f2";    ///< stage 2's converter: "f2" (ARMAR-III) or "generic retargeting" (a robot definition)
  Motion output;                   ///< robot layout, file units (mm, rad, ms)
  Motion f2_raw;                   ///< the converter's output for the unfiltered input (ARMAR-III: f2, what `check --from mmm` checks)
  Motion path;                     ///< adapted path before timing (f2 frames, robot layout)
  std::vector<char> path_frame_solved;   ///< per path frame: solved by the retargeting (any round)
  validate::RobotCheck input_check;      ///< the check of f2_raw
  validate::RobotCheck output_check;     ///< the final check of output
  FilterReport filter;
  RetargetPathReport retarget;     ///< of the last round
  bool retimed = false;
  RetimeReport retime;             ///< stretch mode
  SmoothReport smooth;             ///< keep mode
  std::vector<SegmentDeviation> segments;
  std::vector<HandDeviation> hands;
  int frame_largest_deviation = -1;  ///< path frame with the largest segment deviation (definition robots: the largest error against the MMM)
  double largest_deviation_deg = 0;
  /// Smallest self-distance per frame [mm] (+∞ when no checked pair is within 100 mm): of f2_raw
  /// (per input frame) and of output (per output frame), for the report's clearance timeline.
  std::vector<double> clearance_f2_mm, clearance_out_mm;
  // Robots given by a definition:
  converters::RobotRetargetReport robot_retarget;  ///< the retargeting of the filtered motion
  converters::SettleReport settle;                 ///< the low-passed robot path put back on its contacts (legged robots)
  /// The adapted path against the MMM motion it came from (unfiltered), per definition segment:
  /// what `mmmsim score --to ROBOT` measures (RobotRetarget::segmentErrorsDeg).
  std::vector<SegmentDeviation> score;
  std::vector<FootFigures> feet;   ///< of the final output (legged robots)
  double dynamics_acceleration_cap = 0;  ///< the last round's cap as a fraction of the peaks (0: none was needed)
  double dynamics_stretch = 1;           ///< the last round's uniform slow-down for the dynamics (1: none)
  std::vector<AdaptRound> rounds;
  std::vector<Unresolved> unresolved;  ///< empty when pass
  double seconds_filter = 0, seconds_retarget = 0, seconds_timing = 0, seconds_check = 0;
};

/// Runs the four stages on `mmm` (mmmLayout(), file units) for `robot`: ARMAR-III through f2 and
/// the constrained retargeting; a robot given by a definition (G1) through the generic retargeting
/// (stance pins, floor, balance), its timing and dynamics rounds (adapt_definition.cpp).
/// Throws UsageError for a robot with neither, InputError for input the checker
/// rejects as input (layout, sizes) or irregular timestamps the filter or timing cannot use.
AdaptResult adaptMotion(const Motion& mmm, const std::shared_ptr<const validate::Robot>& robot, const AdaptOptions& options);

/// The definition robot's pipeline on its own (adaptMotion calls it for such robots).
AdaptResult adaptOnDefinition(const Motion& mmm, const std::shared_ptr<const validate::Robot>& robot, const AdaptOptions& options);

}  // namespace mmmsim::adapt

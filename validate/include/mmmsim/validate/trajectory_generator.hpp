#pragma once
// A seeded generator of robot trajectories for testing the checker (and anything downstream of
// it): smooth (minimum-jerk between random keyframes), inside the joint ranges with room to
// spare, below the velocity and acceleration limits, and verified collision-free with a
// clearance by the checker itself; plus injection of exactly one violation of a chosen kind at a
// random frame, with the frames where the checker must report it.
#include <memory>
#include <random>
#include <string>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/validate/check_options.hpp"
#include "mmmsim/validate/limits.hpp"
#include "mmmsim/validate/reason_code.hpp"
#include "mmmsim/validate/robot.hpp"
#include "mmmsim/validate/run_checks.hpp"

namespace mmmsim::validate {

struct GeneratorOptions {
  int segments = 2;                  ///< minimum-jerk segments (keyframes = segments + 1)
  double rate_hz = 100;
  double interior = 0.05;            ///< keyframes stay this fraction of the range away from each bound
  double excursion_rad = 0.5;        ///< and within ± this of the joint's home (0 moved into the range); metres for slides,
                                     ///< and within 80 % of how far the joint alone can move from home without a collision
  double speed_fraction = 0.7;       ///< peak |velocity| ≤ this × the joint's limit
  double accel_fraction = 0.7;       ///< peak |acceleration| ≤ this × the joint's limit
  double min_segment_s = 0.3;
  double clearance_mm = 0.5;         ///< the generated motion keeps at least this distance everywhere
  int max_attempts = 1000;           ///< fail (std::runtime_error) after this many rejected motions
};


enum class InjectionKind {
  JointLimit,              ///< one frame of one joint 0.02 beyond its range
  Velocity,                ///< one joint steps 3 × its velocity limit × Δt between two frames
  Acceleration,            ///< one joint's velocity changes by 3 × its acceleration limit × Δt at one frame (kept below the velocity limit)
  Jump,                    ///< one frame of one joint 0.6 rad (m) off
  CollisionAtFrame,        ///< one frame of one arm replaced by a penetrating pose
  CollisionBetweenFrames,  ///< two frames of one arm replaced by clear poses whose straight path penetrates
  NonFinite,               ///< one value NaN
  Timestamp,               ///< one timestamp repeated, decreasing or irregular
};
inline constexpr int kInjectionKindCount = 8;
const char* injectionName(InjectionKind kind);

/// What was injected and where the checker must find it: a violation with `code` whose frame
/// range covers [frame_first, frame_last] and extends at most one frame beyond either end.
struct Injection {
  InjectionKind kind = InjectionKind::JointLimit;
  ReasonCode code = ReasonCode::JointLimit;
  int frame_first = 0, frame_last = 0;
  int joint = -1;  ///< trajectory column changed (−1: several or none)
  std::string describe() const;
};

class TrajectoryGenerator {
 public:
  /// Works out where keyframes may lie (see GeneratorOptions). Throws std::runtime_error when
  /// the robot's home pose is not collision-free.
  TrajectoryGenerator(const Robot& robot, const Limits& limits, const GeneratorOptions& options = {});
  ~TrajectoryGenerator();

  /// One clean trajectory in the robot's layout (file units). Deterministic for a given rng
  /// state. Throws std::runtime_error after max_attempts rejected candidates.
  Motion clean(std::mt19937_64& rng);
  /// Candidates rejected by the last clean() call (for statistics).
  int lastRejections() const { return last_rejections_; }

  /// Injects one violation into `motion` (a clean trajectory of the robot, at least 12 frames).
  /// Throws std::runtime_error when no suitable joint or pose is found.
  Injection inject(Motion& motion, InjectionKind kind, std::mt19937_64& rng);

 private:
  struct State;
  const Robot& robot_;
  Limits limits_;
  GeneratorOptions options_;
  std::unique_ptr<State> state_;
  int last_rejections_ = 0;
};

/// True when `result` holds a violation satisfying `injection` (and, for CollisionBetweenFrames,
/// every SELF_COLLISION is between frames only); `why` says what was missing.
bool injectionFound(const Injection& injection, const CheckResult& result, std::string* why = nullptr);

}  // namespace mmmsim::validate

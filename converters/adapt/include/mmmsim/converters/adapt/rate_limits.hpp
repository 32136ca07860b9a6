#pragma once
// Per-joint rate limits of a robot and the pre-flight checker's finite-difference definitions of
// velocity and acceleration (validate/src/velocity_check.cpp, acceleration_check.cpp), for the
// timing stage of `mmmsim adapt`. MuJoCo units: radians for hinges, metres for slides.
#include <Eigen/Core>
#include <vector>

namespace mmmsim::adapt {

/// Frames × joints, MuJoCo units (rad, m); row-major so that one frame is contiguous.
using PathMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// One entry per joint (column of a PathMatrix): max |dq/dt| [rad/s or m/s] and max |d²q/dt²|
/// [rad/s² or m/s²]. Every entry > 0; +infinity means "not limited".
struct RateLimits {
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
};

/// True when every frame meets the checker's definitions at `fraction` × the limits: for each step
/// k, |q_k − q_{k−1}| / dt ≤ fraction·v and |q_k − q_{k−1}| ≤ max_step (JUMP), and for each inner
/// frame |v1 − v0| / (0.5·(dt0 + dt1)) ≤ fraction·a with v0, v1 the adjacent finite-difference
/// velocities (dt from timestamps_ms, in seconds). A violation is value > limit (strict), as in
/// the checker. Steps with dt ≤ 0 count as violations here (the checker's TIMESTAMP reports them).
bool meetsRateLimits(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                     double fraction = 1.0, double max_step = 0.5);

/// The same test for one joint: `values` has one entry per frame (stride `stride` apart).
bool jointMeetsRateLimits(const double* values, int stride, const std::vector<double>& timestamps_ms,
                          double velocity_limit, double acceleration_limit, double fraction = 1.0,
                          double max_step = 0.5);

/// The checker's TIMESTAMP rule: strictly increasing, every step within `tolerance` (1 %) of the
/// median step (the upper median, as validate/src/timestamp_check.cpp takes it).
bool timestampsRegular(const std::vector<double>& timestamps_ms, double tolerance = 0.01);

/// The checker's median step [ms] (the element at size/2 of the sorted steps); 0 for < 2 stamps.
double medianStepMs(const std::vector<double>& timestamps_ms);

/// Frames and timestamps agree, timestamps finite and increasing, every value finite; else
/// std::invalid_argument naming `where`.
void requireValidSamples(const PathMatrix& q, const std::vector<double>& timestamps_ms, const char* where);

/// Throws std::invalid_argument unless q has one row per timestamp, timestamps strictly increase,
/// q is finite and the limits have one positive entry per joint. `where` prefixes the message.
void requireValidPath(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                      const char* where);

}  // namespace mmmsim::adapt

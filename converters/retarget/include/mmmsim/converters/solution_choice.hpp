#pragma once
// How every converter picks among equivalent joint solutions (SPEC §5): joint limits first,
// then continuity with the previous frame (or, with no previous frame, nearness to zero).
// Angles equal modulo 2π count as candidates too, so ranges wider than 2π (platform yaw) and
// long turning motions unwrap instead of jumping. Fixed-size, allocation-free.
#include <Eigen/Core>
#include <array>
#include <cmath>
#include <limits>

namespace mmmsim::converters {

/// A joint's allowed interval [lo, hi] in radians; the default is unlimited.
struct AngleRange {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool contains(double q, double tol = kInRangeTolerance) const { return q >= lo - tol && q <= hi + tol; }
  /// Values within this of a bound count as inside it (round-trip noise at a limit).
  static constexpr double kInRangeTolerance = 1e-12;
};

/// How far q lies outside r (0 inside, within the tolerance) [rad].
inline double rangeViolation(double q, const AngleRange& r) {
  if (r.contains(q)) return 0.0;
  return q < r.lo ? r.lo - q : q - r.hi;
}

/// Of q + 2πm, the one inside r if any (the one nearest `reference` if several), else the least
/// violating one (then the nearest). Candidates: m = −1, 0, 1 (with q in [−π, π] this covers any
/// range within [−3π, 3π]) and the three around `reference` (unbounded unwrapping).
inline double bestRepresentative(double q, const AngleRange& r, double reference) {
  if (r.contains(q) && std::abs(q - reference) <= M_PI) return q;  // fast path: no other candidate can win
  double best = q, best_violation = std::numeric_limits<double>::infinity(), best_distance = best_violation;
  // With |reference| < 2π the three around it are among m = −2…2; usually −1…1 suffice.
  const bool far = std::abs(reference) >= 2.0 * M_PI || std::abs(q) > M_PI;
  const double m0 = far ? std::nearbyint((reference - q) / (2.0 * M_PI)) : 0.0;
  const double ms[6] = {-1, 0, 1, m0 - 1, m0, m0 + 1};
  for (int k = 0; k < (far ? 6 : 3); ++k) {
    const double m = ms[k];
    const double c = q + 2.0 * M_PI * m;
    const double v = rangeViolation(c, r), d = std::abs(c - reference);
    if (v < best_violation || (v == best_violation && d < best_distance)) {
      best = c;
      best_violation = v;
      best_distance = d;
    }
  }
  return best;
}

/// Result of choosing between two solutions.
struct BranchChoice {
  int index = 0;              ///< which candidate was taken
  double violation_rad = 0;   ///< summed limit violation of the chosen one (0 = within limits)
  bool other_in_limits = false;  ///< the other candidate was also within limits (ambiguous)
};

/// Adjusts every angle of both candidates to its best 2π representative, then takes the one with
/// the smaller limit violation; on a tie (both within limits, or equally outside) the one nearer
/// `previous` (sum of squared differences) or, without a previous frame, nearer zero.
template <int N>
BranchChoice chooseBranch(std::array<Eigen::Matrix<double, N, 1>, 2>& candidates, const std::array<AngleRange, N>& ranges,
                          const Eigen::Matrix<double, N, 1>* previous) {
  double violation[2] = {0, 0}, distance[2] = {0, 0};
  for (int c = 0; c < 2; ++c) {
    for (int k = 0; k < N; ++k) {
      const double ref = previous ? (*previous)[k] : 0.0;
      double& q = candidates[c][k];
      q = bestRepresentative(q, ranges[k], ref);
      violation[c] += rangeViolation(q, ranges[k]);
      distance[c] += (q - ref) * (q - ref);
    }
  }
  BranchChoice out;
  if (violation[1] < violation[0] || (violation[1] == violation[0] && distance[1] < distance[0])) out.index = 1;
  out.violation_rad = violation[out.index];
  out.other_in_limits = violation[1 - out.index] == 0.0 && violation[out.index] == 0.0;
  return out;
}

}  // namespace mmmsim::converters

#pragma once
// The time-optimal plan of the stretch re-timing (time_parameterization.cpp): a grid in the path
// parameter s (frame index), the TOPP-RA-style backward pass (the largest ṡ² at each point from
// which the end stays reachable) and forward pass (the largest admissible s̈ each step).
#include <vector>

#include "mmmsim/converters/adapt/rate_limits.hpp"
#include "pchip_path.hpp"

namespace mmmsim::adapt::detail {

/// The s grid: input intervals k subdivided into m_k equal steps, plus the end point s = N − 1.
struct Grid {
  std::vector<int> interval;   ///< input interval of each point (the last point: N − 2, at u = 1)
  std::vector<double> u;       ///< position in that interval, [0, 1)
  std::vector<double> delta;   ///< Δs to the next point (0 for the last)

  int size() const { return static_cast<int>(u.size()); }
  double s(int i) const { return interval[i] + u[i]; }

  void build(const std::vector<int>& steps_per_interval) {
    interval.clear();
    u.clear();
    delta.clear();
    const int intervals = static_cast<int>(steps_per_interval.size());
    for (int k = 0; k < intervals; ++k) {
      const int m = steps_per_interval[k];
      for (int i = 0; i < m; ++i) {
        interval.push_back(k);
        u.push_back(static_cast<double>(i) / m);
        delta.push_back(1.0 / m);
      }
    }
    interval.push_back(intervals - 1);
    u.push_back(1.0);
    delta.push_back(0.0);
  }
};

/// One time-optimal plan on a grid: x_i = ṡ², u_i = s̈ on [s_i, s_i+1], t_i [s] at the points.
struct Plan {
  std::vector<double> x, u, t;
};

/// Plans on `grid` along `path` under fraction × the limits (velocities also ≤ max_velocity, the
/// JUMP bound per output period) with ṡ ≤ 1/input_dt_s[k] on input interval k. Throws
/// std::runtime_error when the path admits no motion somewhere.
void planOnGrid(const Grid& grid, const PchipPath& path, const RateLimits& limits,
                const std::vector<double>& input_dt_s, double fraction, double max_velocity, Plan& plan);

/// Plan time [s] at which the plan passes s.
double timeAt(const Grid& grid, const Plan& plan, double s);

}  // namespace mmmsim::adapt::detail

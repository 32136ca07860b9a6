#include "mmmsim/converters/adapt/rate_limits.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace mmmsim::adapt {

bool jointMeetsRateLimits(const double* values, int stride, const std::vector<double>& timestamps_ms,
                          double velocity_limit, double acceleration_limit, double fraction, double max_step) {
  const int n = static_cast<int>(timestamps_ms.size());
  const double v_max = fraction * velocity_limit;
  const double a_max = fraction * acceleration_limit;
  double previous_velocity = 0, previous_dt_s = 0;
  for (int k = 1; k < n; ++k) {
    const double dt_s = (timestamps_ms[k] - timestamps_ms[k - 1]) * 1e-3;
    if (!(dt_s > 0)) return false;
    const double step = values[static_cast<long>(k) * stride] - values[static_cast<long>(k - 1) * stride];
    if (!(std::abs(step) <= max_step)) return false;  // NaN fails
    const double velocity = step / dt_s;
    if (!(std::abs(velocity) <= v_max)) return false;
    if (k >= 2) {
      const double accel = std::abs(velocity - previous_velocity) / (0.5 * (previous_dt_s + dt_s));
      if (!(accel <= a_max)) return false;
    }
    previous_velocity = velocity;
    previous_dt_s = dt_s;
  }
  return true;
}

bool meetsRateLimits(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                     double fraction, double max_step) {
  for (int j = 0; j < q.cols(); ++j)
    if (!jointMeetsRateLimits(q.data() + j, static_cast<int>(q.cols()), timestamps_ms, limits.velocity[j],
                              limits.acceleration[j], fraction, max_step))
      return false;
  return true;
}

double medianStepMs(const std::vector<double>& timestamps_ms) {
  if (timestamps_ms.size() < 2) return 0;
  std::vector<double> steps(timestamps_ms.size() - 1);
  for (size_t k = 1; k < timestamps_ms.size(); ++k) steps[k - 1] = timestamps_ms[k] - timestamps_ms[k - 1];
  std::nth_element(steps.begin(), steps.begin() + steps.size() / 2, steps.end());
  return steps[steps.size() / 2];
}

bool timestampsRegular(const std::vector<double>& timestamps_ms, double tolerance) {
  if (timestamps_ms.size() < 2) return true;
  const double median = medianStepMs(timestamps_ms);
  if (!(median > 0)) return false;
  const double tolerance_ms = std::max(1e-6, tolerance * median);
  for (size_t k = 1; k < timestamps_ms.size(); ++k) {
    const double step = timestamps_ms[k] - timestamps_ms[k - 1];
    if (!(step > 0) || std::abs(step - median) > tolerance_ms) return false;
  }
  return true;
}

void requireValidSamples(const PathMatrix& q, const std::vector<double>& timestamps_ms, const char* where) {
  const std::string w = where;
  if (static_cast<size_t>(q.rows()) != timestamps_ms.size())
    throw std::invalid_argument(w + ": " + std::to_string(q.rows()) + " frames but " +
                                std::to_string(timestamps_ms.size()) + " timestamps");
  for (size_t k = 0; k < timestamps_ms.size(); ++k) {
    if (!std::isfinite(timestamps_ms[k]))
      throw std::invalid_argument(w + ": timestamp " + std::to_string(k) + " is not finite");
    if (k > 0 && !(timestamps_ms[k] > timestamps_ms[k - 1]))
      throw std::invalid_argument(w + ": timestamps must increase (frame " + std::to_string(k) + ")");
  }
  if (!q.allFinite()) throw std::invalid_argument(w + ": the path holds a non-finite value");
}

void requireValidPath(const PathMatrix& q, const std::vector<double>& timestamps_ms, const RateLimits& limits,
                      const char* where) {
  const std::string w = where;
  requireValidSamples(q, timestamps_ms, where);
  if (limits.velocity.size() != q.cols() || limits.acceleration.size() != q.cols())
    throw std::invalid_argument(w + ": limits for " + std::to_string(limits.velocity.size()) + "/" +
                                std::to_string(limits.acceleration.size()) + " joints, path has " +
                                std::to_string(q.cols()));
  for (int j = 0; j < q.cols(); ++j)
    if (!(limits.velocity[j] > 0) || !(limits.acceleration[j] > 0))
      throw std::invalid_argument(w + ": limits of joint " + std::to_string(j) + " must be > 0");
}

}  // namespace mmmsim::adapt

#include "mmmsim/validate/timestamp_check.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace mmmsim::validate {

void TimestampCheck::run(const CheckInput& in, ViolationLog& log) const {
  const std::vector<double>& t = in.trajectory->timestamps_ms;
  if (t.size() < 2) return;
  std::vector<double> steps(t.size() - 1);
  for (size_t k = 1; k < t.size(); ++k) steps[k - 1] = t[k] - t[k - 1];
  std::vector<double> sorted;
  for (double s : steps)
    if (std::isfinite(s)) sorted.push_back(s);
  double median = 0;
  if (!sorted.empty()) {
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    median = sorted[sorted.size() / 2];
  }
  const double tolerance_ms = std::max(1e-6, in.options->timestamp_tolerance * std::abs(median));
  for (size_t k = 1; k < t.size(); ++k) {
    const double step = steps[k - 1];
    if (!std::isfinite(step)) continue;  // NONFINITE reports it
    Violation v;
    if (step < 0) {
      v.detail = "decreasing";
      v.excess = -step;
    } else if (step == 0) {
      v.detail = "repeated";
      v.excess = median;
    } else if (!(median > 0) || std::abs(step - median) > tolerance_ms) {
      v.detail = "irregular";
      v.excess = std::abs(step - median);
    } else {
      continue;
    }
    v.code = ReasonCode::Timestamp;
    v.frame_first = v.frame_worst = static_cast<int>(k) - 1;
    v.frame_last = static_cast<int>(k);
    v.value = step;
    v.limit = median;
    log.add(v);
  }
}

}  // namespace mmmsim::validate

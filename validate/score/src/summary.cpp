#include <algorithm>
#include <cmath>
#include <numeric>

#include "mmmsim/validate/converter_score.hpp"

namespace mmmsim::validate {

Summary summarize(std::vector<double> v) {
  Summary s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  const auto quantile = [&](double q) {
    const double pos = q * static_cast<double>(v.size() - 1);
    const size_t lo = static_cast<size_t>(std::floor(pos)), hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (pos - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  s.mean = std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  s.median = quantile(0.5);
  s.p95 = quantile(0.95);
  s.max = v.back();
  return s;
}

}  // namespace mmmsim::validate

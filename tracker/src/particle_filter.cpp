#include "mmmsim/tracker/particle_filter.hpp"

#include <algorithm>
#include <limits>

namespace mmmsim::tracker {

double effectiveSampleSize(const std::vector<double>& w) {
  double s = 0, s2 = 0;
  for (double x : w) {
    s += x;
    s2 += x * x;
  }
  return s2 > 0 ? s * s / s2 : 0.0;
}

double annealingWeights(const std::vector<double>& energies, double ess_fraction, double beta_max, std::vector<double>& weights) {
  const size_t n = energies.size();
  weights.assign(n, 0.0);
  if (n == 0) return 0;
  double e_min = std::numeric_limits<double>::infinity();
  for (double e : energies) e_min = std::min(e_min, e);
  auto fill = [&](double beta) {
    for (size_t i = 0; i < n; ++i) weights[i] = std::exp(-beta * (energies[i] - e_min));
  };
  const double target = std::clamp(ess_fraction, 1e-6, 1.0) * static_cast<double>(n);
  double lo = 0.0, hi = beta_max;
  fill(hi);
  double beta = hi;
  if (effectiveSampleSize(weights) < target) {
    // Bisection in log space between a tiny β (ESS ≈ N) and β_max.
    double log_lo = std::log(1e-6), log_hi = std::log(beta_max);
    for (int it = 0; it < 40; ++it) {
      const double mid = 0.5 * (log_lo + log_hi);
      fill(std::exp(mid));
      if (effectiveSampleSize(weights) < target)
        log_hi = mid;
      else
        log_lo = mid;
    }
    beta = std::exp(log_lo);
    fill(beta);
  }
  (void)lo;
  double sum = 0;
  for (double w : weights) sum += w;
  for (double& w : weights) w /= sum;
  return beta;
}

void systematicResample(const std::vector<double>& w, int count, double u0, std::vector<int>& indices) {
  indices.resize(static_cast<size_t>(count));
  const int n = static_cast<int>(w.size());
  double cumulative = w.empty() ? 0 : w[0];
  int j = 0;
  for (int k = 0; k < count; ++k) {
    const double u = (u0 + k) / count;
    while (u > cumulative && j < n - 1) cumulative += w[static_cast<size_t>(++j)];
    indices[static_cast<size_t>(k)] = j;
  }
}

HmcState weightedMean(const std::vector<HmcState>& particles, const std::vector<double>& w) {
  HmcState m = HmcState::Zero();
  for (size_t i = 0; i < particles.size(); ++i) m += w[i] * particles[i];
  return m;
}

}  // namespace mmmsim::tracker

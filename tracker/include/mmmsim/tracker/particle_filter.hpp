#pragma once
// Building blocks of the annealed particle filter: a counter-based random generator (results do
// not depend on the thread that draws them), systematic resampling, the annealing exponent that
// gives a wanted effective sample size, and the weighted mean.
#include <cmath>
#include <cstdint>
#include <vector>

#include "mmmsim/tracker/hmc_body.hpp"

namespace mmmsim::tracker {

/// SplitMix64 stream seeded from (seed, a, b, c): frame, layer, particle index and so on.
class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t a, std::uint64_t b = 0, std::uint64_t c = 0)
      : state_(mix(seed ^ mix(a + 0x9E3779B97F4A7C15ull * (1 + mix(b + 0x632BE59BD9B4E019ull * (1 + c)))))) {}
  std::uint64_t next() {
    state_ += 0x9E3779B97F4A7C15ull;
    return mix(state_);
  }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Standard normal (Box–Muller; the second value is kept for the next call).
  double normal() {
    if (has_spare_) {
      has_spare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform(), u2 = uniform();
    const double r = std::sqrt(-2.0 * std::log(u1));
    spare_ = r * std::sin(6.283185307179586 * u2);
    has_spare_ = true;
    return r * std::cos(6.283185307179586 * u2);
  }

 private:
  static std::uint64_t mix(std::uint64_t z) {
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::uint64_t state_;
  double spare_ = 0;
  bool has_spare_ = false;
};

/// Effective sample size (Σw)²/Σw² of unnormalised weights.
double effectiveSampleSize(const std::vector<double>& weights);

/// Weights w_i = exp(−β (E_i − E_min)) with β chosen by bisection so that the effective sample size
/// is `ess_fraction`·N (the annealed particle filter's survival rate); β ≤ beta_max.
/// Returns β; `weights` gets the normalised weights.
double annealingWeights(const std::vector<double>& energies, double ess_fraction, double beta_max, std::vector<double>& weights);

/// Systematic resampling: `count` indices drawn by one uniform offset u0 ∈ [0, 1).
void systematicResample(const std::vector<double>& normalised_weights, int count, double u0, std::vector<int>& indices);

/// Σ w_i q_i for normalised weights.
HmcState weightedMean(const std::vector<HmcState>& particles, const std::vector<double>& normalised_weights);

}  // namespace mmmsim::tracker

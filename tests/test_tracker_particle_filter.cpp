// The annealed particle filter's building blocks: counter-based random numbers, the annealing
// exponent for a wanted survival rate, systematic resampling and the weighted mean.
#include <gtest/gtest.h>

#include <cmath>

#include "mmmsim/tracker/particle_filter.hpp"

using namespace mmmsim::tracker;

TEST(TrackerParticleFilter, CounterRngIsReproducibleAndStandardNormal) {
  CounterRng a(5, 1, 2, 3), b(5, 1, 2, 3), c(5, 1, 2, 4);
  EXPECT_EQ(a.next(), b.next());
  EXPECT_NE(CounterRng(5, 1, 2, 3).next(), c.next());
  CounterRng r(9, 0);
  double sum = 0, sum2 = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = r.normal();
    sum += x;
    sum2 += x * x;
  }
  EXPECT_NEAR(sum / n, 0.0, 0.01);
  EXPECT_NEAR(sum2 / n, 1.0, 0.02);
  for (int i = 0; i < 1000; ++i) {
    const double u = r.uniform();
    ASSERT_GE(u, 0.0);
    ASSERT_LT(u, 1.0);
  }
}

TEST(TrackerParticleFilter, AnnealingWeightsHitTheSurvivalRate) {
  std::vector<double> energies;
  for (int i = 0; i < 1000; ++i) energies.push_back(0.01 * i + 0.5 * std::sin(i * 0.37));
  std::vector<double> w;
  for (double target : {0.1, 0.3, 0.6}) {
    const double beta = annealingWeights(energies, target, 1e6, w);
    EXPECT_GT(beta, 0);
    double sum = 0;
    for (double x : w) sum += x;
    EXPECT_NEAR(sum, 1.0, 1e-12);
    EXPECT_NEAR(effectiveSampleSize(w) / 1000.0, target, 0.01) << target;
  }
  // Lower energy, higher weight.
  EXPECT_GT(w[0], w[999]);
  // Equal energies: uniform weights.
  annealingWeights(std::vector<double>(10, 3.0), 0.3, 1e6, w);
  for (double x : w) EXPECT_NEAR(x, 0.1, 1e-12);
}

TEST(TrackerParticleFilter, SystematicResamplingFollowsTheWeights) {
  const std::vector<double> w = {0.5, 0.0, 0.25, 0.25};
  std::vector<int> idx;
  systematicResample(w, 8, 0.3, idx);
  ASSERT_EQ(idx.size(), 8u);
  int counts[4] = {};
  for (int i : idx) ++counts[i];
  EXPECT_EQ(counts[0], 4);
  EXPECT_EQ(counts[1], 0);
  EXPECT_EQ(counts[2], 2);
  EXPECT_EQ(counts[3], 2);
  EXPECT_TRUE(std::is_sorted(idx.begin(), idx.end()));
}

TEST(TrackerParticleFilter, WeightedMean) {
  std::vector<HmcState> p(2, HmcState::Zero());
  p[0][0] = 1.0;
  p[1][0] = 3.0;
  p[1][13] = 2.0;
  const HmcState m = weightedMean(p, {0.25, 0.75});
  EXPECT_DOUBLE_EQ(m[0], 2.5);
  EXPECT_DOUBLE_EQ(m[13], 1.5);
}

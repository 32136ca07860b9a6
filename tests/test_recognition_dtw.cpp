// Banded DTW, its lower bound and the pruned nearest-template search.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "mmmsim/recognition/dtw.hpp"

namespace mmmsim::recognition {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

FrameMatrix randomWalk(std::mt19937_64& rng, int n, int dims) {
  std::normal_distribution<double> step(0, 0.1);
  FrameMatrix m(n, dims);
  m.row(0).setZero();
  for (int i = 1; i < n; ++i)
    for (int d = 0; d < dims; ++d) m(i, d) = m(i - 1, d) + step(rng);
  return m;
}

// Textbook DTW over the full matrix with the band, for comparison.
double naiveDtw(const FrameMatrix& a, const FrameMatrix& b, int band, const std::vector<double>& w) {
  const int n = static_cast<int>(a.rows());
  std::vector<std::vector<double>> D(n + 1, std::vector<double>(n + 1, kInf));
  D[0][0] = 0;
  for (int i = 1; i <= n; ++i)
    for (int j = 1; j <= n; ++j) {
      if (std::abs(i - j) > band) continue;
      double c = 0;
      for (int d = 0; d < a.cols(); ++d) c += w[d] * (a(i - 1, d) - b(j - 1, d)) * (a(i - 1, d) - b(j - 1, d));
      D[i][j] = c + std::min({D[i - 1][j], D[i][j - 1], D[i - 1][j - 1]});
    }
  return D[n][n];
}

TEST(RecognitionDtw, MatchesTheTextbookRecurrenceAndBoundsHold) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> weight(0.1, 2.0);
  DtwScratch scratch;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 5 + static_cast<int>(rng() % 30), dims = 1 + static_cast<int>(rng() % 6), band = static_cast<int>(rng() % n);
    const FrameMatrix a = randomWalk(rng, n, dims), b = randomWalk(rng, n, dims);
    std::vector<double> w(static_cast<size_t>(dims));
    for (double& x : w) x = weight(rng);
    const double d = dtw(a, b, band, w.data(), kInf, scratch);
    EXPECT_NEAR(d, naiveDtw(a, b, band, w), 1e-9 * (1 + d));
    // Band 0 is the weighted squared Euclidean distance; a wider band can only lower it.
    double euclid = 0;
    for (int i = 0; i < n; ++i)
      for (int k = 0; k < dims; ++k) euclid += w[k] * (a(i, k) - b(i, k)) * (a(i, k) - b(i, k));
    EXPECT_NEAR(dtw(a, b, 0, w.data(), kInf, scratch), euclid, 1e-9 * (1 + euclid));
    EXPECT_LE(d, euclid + 1e-12);
    // LB_Keogh never exceeds DTW with the same band.
    const double lb = lbKeogh(a, envelope(b, band), w.data(), kInf);
    EXPECT_LE(lb, d + 1e-12);
    // Early abandoning: +∞ only when the value is above the threshold; otherwise exact.
    const double abandoned = dtw(a, b, band, w.data(), 0.5 * d, scratch);
    EXPECT_TRUE(std::isinf(abandoned) || std::abs(abandoned - d) < 1e-12);
    EXPECT_NEAR(dtw(a, b, band, w.data(), 2 * d + 1e-9, scratch), d, 1e-12);
    // The path's frame costs add up to the DTW value.
    double along = 0;
    const auto path = dtwPath(a, b, band, w.data());
    EXPECT_EQ(path.front(), std::make_pair(0, 0));
    EXPECT_EQ(path.back(), std::make_pair(n - 1, n - 1));
    for (const auto& [i, j] : path) {
      EXPECT_LE(std::abs(i - j), band);
      for (int k = 0; k < dims; ++k) along += w[k] * (a(i, k) - b(j, k)) * (a(i, k) - b(j, k));
    }
    EXPECT_NEAR(along, d, 1e-9 * (1 + d));
  }
}

TEST(RecognitionDtw, IsZeroOnItselfAndAbsorbsAShift) {
  std::mt19937_64 rng(6);
  const FrameMatrix a = randomWalk(rng, 40, 3);
  DtwScratch scratch;
  const std::vector<double> w{1, 1, 1};
  EXPECT_EQ(dtw(a, a, 4, w.data(), kInf, scratch), 0.0);
  // A copy delayed by 2 frames costs only at the ends with a band ≥ 2.
  FrameMatrix shifted = a;
  for (int i = 39; i >= 2; --i) shifted.row(i) = a.row(i - 2);
  shifted.row(1) = a.row(0);
  const double banded = dtw(a, shifted, 3, w.data(), kInf, scratch), rigid = dtw(a, shifted, 0, w.data(), kInf, scratch);
  EXPECT_LT(banded, 0.1 * rigid);
}

}  // namespace
}  // namespace mmmsim::recognition

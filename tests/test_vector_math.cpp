// The batched sin/cos and atan2 of the f2 hot path (vector_math.hpp) against the scalar libm
// functions: every batch length up to two frames' worth (full vectors and every tail), random
// and special arguments, within libmvec's documented 4 ulp.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "mmmsim/converters/vector_math.hpp"

using namespace mmmsim::converters;

namespace {

// Distance in units in the last place between two finite doubles (0 for equal, also ±0).
int64_t ulpDistance(double a, double b) {
  auto ordered = [](double x) {
    const auto i = std::bit_cast<int64_t>(x);
    return i < 0 ? std::numeric_limits<int64_t>::min() - i : i;
  };
  const int64_t d = ordered(a) - ordered(b);
  return d < 0 ? -d : d;
}

constexpr int64_t kUlp = 4;

TEST(VectorMath, SinCosMatchesLibmForEveryBatchLength) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-10.0, 10.0);
  for (int n = 0; n <= 54; ++n) {
    std::vector<double> x(n), s(n + 1, 42.0), c(n + 1, 42.0);
    for (double& v : x) v = u(rng);
    sinCosBatch(x.data(), s.data(), c.data(), n);
    for (int i = 0; i < n; ++i) {
      EXPECT_LE(ulpDistance(s[i], std::sin(x[i])), kUlp) << "n " << n << " i " << i << " x " << x[i];
      EXPECT_LE(ulpDistance(c[i], std::cos(x[i])), kUlp) << "n " << n << " i " << i << " x " << x[i];
    }
    EXPECT_EQ(s[n], 42.0) << "wrote past the end, n " << n;  // the tail goes through a copy
    EXPECT_EQ(c[n], 42.0) << "wrote past the end, n " << n;
  }
}

TEST(VectorMath, SinCosSpecialArguments) {
  const double x[] = {0.0, -0.0, M_PI, -M_PI, M_PI / 2, 1e-300, 1e6, -1e6, std::nan("")};
  constexpr int n = sizeof(x) / sizeof(x[0]);
  double s[n], c[n];
  sinCosBatch(x, s, c, n);
  for (int i = 0; i + 1 < n; ++i) {
    EXPECT_LE(ulpDistance(s[i], std::sin(x[i])), kUlp) << "x " << x[i];
    EXPECT_LE(ulpDistance(c[i], std::cos(x[i])), kUlp) << "x " << x[i];
  }
  EXPECT_TRUE(std::signbit(s[1])) << "sin(−0) is −0";
  EXPECT_TRUE(std::isnan(s[n - 1]) && std::isnan(c[n - 1])) << "NaN in, NaN out";
}

TEST(VectorMath, Atan2MatchesLibmForEveryBatchLengthAndQuadrant) {
  std::mt19937_64 rng(8);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int n = 0; n <= 54; ++n) {
    std::vector<double> y(n), x(n), q(n + 1, 42.0);
    for (int i = 0; i < n; ++i) y[i] = g(rng), x[i] = g(rng);
    atan2Batch(y.data(), x.data(), q.data(), n);
    for (int i = 0; i < n; ++i) EXPECT_LE(ulpDistance(q[i], std::atan2(y[i], x[i])), kUlp) << "y " << y[i] << " x " << x[i];
    EXPECT_EQ(q[n], 42.0) << "wrote past the end, n " << n;
  }
}

// The branch cut matters to the solvers (they map −π to π afterwards): the sign of a zero
// sine must survive, and unnormalised (sin, cos) pairs of any scale give the same angle.
TEST(VectorMath, Atan2SignedZerosAxesAndScale) {
  const double y[] = {0.0, -0.0, 0.0, -0.0, 1.0, -1.0, 0.0, 3e-200, 1e200, std::nan("")};
  const double x[] = {-1.0, -1.0, 1.0, 1.0, 0.0, 0.0, 0.0, -5e-200, 1e200, 1.0};
  constexpr int n = sizeof(y) / sizeof(y[0]);
  double q[n];
  atan2Batch(y, x, q, n);
  EXPECT_EQ(q[0], M_PI);
  EXPECT_EQ(q[1], -M_PI);
  EXPECT_EQ(q[2], 0.0);
  EXPECT_TRUE(std::signbit(q[3]));
  for (int i = 4; i + 1 < n; ++i) EXPECT_LE(ulpDistance(q[i], std::atan2(y[i], x[i])), kUlp) << "y " << y[i] << " x " << x[i];
  EXPECT_TRUE(std::isnan(q[n - 1]));
}

TEST(VectorMath, NamesItsBackend) {
  const std::string backend = vectorMathBackend();
  EXPECT_TRUE(backend == "avx2" || backend == "sse2" || backend == "scalar") << backend;
  if (const char* wanted = std::getenv("MMMSIM_VECTOR_MATH")) {
    EXPECT_EQ(backend, wanted);  // the CTest runs with sse2 and scalar (tests/CMakeLists.txt)
    return;
  }
#if defined(__x86_64__) && defined(__GLIBC__) && (__GLIBC__ > 2 || __GLIBC_MINOR__ >= 35)
  EXPECT_NE(backend, "scalar") << "glibc ≥ 2.35 on x86-64 has libmvec; the build did not find it";
#endif
}

}  // namespace

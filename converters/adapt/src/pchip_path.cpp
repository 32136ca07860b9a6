#include "pchip_path.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::adapt::detail {

namespace {

/// End tangent from the two nearest slopes, limited to |m| ≤ |δ_end| so that, with the interior
/// tangents' |m| ≤ 2|δ|, every interval satisfies Fritsch–Carlson's α² + β² ≤ 9 (monotone).
double endTangent(double delta_end, double delta_next) {
  if (delta_end == 0) return 0;
  const double m = 0.5 * (3 * delta_end - delta_next);
  if (m * delta_end <= 0) return 0;
  return std::abs(m) > std::abs(delta_end) ? delta_end : m;
}

}  // namespace

PchipPath::PchipPath(const PathMatrix& q) : q_(q), m_(q.rows(), q.cols()) {
  const int n = frames(), nj = joints();
  if (n < 2) {
    m_.setZero();
    return;
  }
  for (int j = 0; j < nj; ++j) {
    if (n == 2) {
      m_(0, j) = m_(1, j) = q(1, j) - q(0, j);
      continue;
    }
    for (int k = 1; k + 1 < n; ++k) {
      const double d0 = q(k, j) - q(k - 1, j), d1 = q(k + 1, j) - q(k, j);
      // Harmonic mean of same-sign slopes (≤ 2·min(|d0|, |d1|)); 0 at extrema and flats.
      m_(k, j) = d0 * d1 > 0 ? 2 * d0 * d1 / (d0 + d1) : 0.0;
    }
    m_(0, j) = endTangent(q(1, j) - q(0, j), q(2, j) - q(1, j));
    m_(n - 1, j) = endTangent(q(n - 1, j) - q(n - 2, j), q(n - 2, j) - q(n - 3, j));
  }
}

void PchipPath::evaluate(double s, double* out) const {
  const int n = frames(), nj = joints();
  if (n < 2) {
    for (int j = 0; j < nj; ++j) out[j] = q_(0, j);
    return;
  }
  const int k = std::clamp(static_cast<int>(std::floor(s)), 0, n - 2);
  const double u = std::clamp(s - k, 0.0, 1.0);
  const double* p0 = q_.data() + static_cast<long>(k) * nj;
  const double* p1 = p0 + nj;
  const double* m0 = m_.data() + static_cast<long>(k) * nj;
  const double* m1 = m0 + nj;
  for (int j = 0; j < nj; ++j) {
    // q = p0 + u·(m0 + u·(b + u·c)): exact at u = 0 and on flat stretches (δ = m0 = m1 = 0).
    const double delta = p1[j] - p0[j];
    const double b = 3 * delta - 2 * m0[j] - m1[j], c = m0[j] + m1[j] - 2 * delta;
    out[j] = p0[j] + u * (m0[j] + u * (b + u * c));
  }
  if (u == 1.0)
    for (int j = 0; j < nj; ++j) out[j] = p1[j];  // exact at the samples
}

void PchipPath::derivatives(int k, double u, double* d1, double* d2) const {
  const int nj = joints();
  const double* p0 = q_.data() + static_cast<long>(k) * nj;
  const double* p1 = p0 + nj;
  const double* m0 = m_.data() + static_cast<long>(k) * nj;
  const double* m1 = m0 + nj;
  for (int j = 0; j < nj; ++j) {
    const double delta = p1[j] - p0[j];
    const double b = 3 * delta - 2 * m0[j] - m1[j];  // q = p0 + m0 u + b u² + c u³
    const double c = m0[j] + m1[j] - 2 * delta;
    d1[j] = m0[j] + (2 * b + 3 * c * u) * u;
    d2[j] = 2 * b + 6 * c * u;
  }
}

}  // namespace mmmsim::adapt::detail

#include "mmmsim/converters/adapt/euler_quaternion.hpp"

#include <cmath>
#include <limits>

#include "mmmsim/converters/vector_math.hpp"

namespace mmmsim::adapt {

void QuaternionColumns::resize(int n) {
  w.resize(static_cast<size_t>(n));
  x.resize(static_cast<size_t>(n));
  y.resize(static_cast<size_t>(n));
  z.resize(static_cast<size_t>(n));
}

void xzyToQuaternions(const double* alpha, const double* beta, const double* gamma, int n, QuaternionColumns& q,
                      std::vector<double>& scratch) {
  q.resize(n);
  scratch.resize(static_cast<size_t>(9) * n);
  double* half = scratch.data();  // 3n half angles, then 3n sines, 3n cosines
  double* s = half + 3 * n;
  double* c = s + 3 * n;
  for (int i = 0; i < n; ++i) half[i] = 0.5 * alpha[i], half[n + i] = 0.5 * beta[i], half[2 * n + i] = 0.5 * gamma[i];
  converters::sinCosBatch(half, s, c, 3 * n);
  // qx(α)·qz(β)·qy(γ) written out, with sa = sin(α/2), ca = cos(α/2), …
  for (int i = 0; i < n; ++i) {
    const double sa = s[i], ca = c[i], sb = s[n + i], cb = c[n + i], sc = s[2 * n + i], cc = c[2 * n + i];
    q.w[i] = ca * cb * cc + sa * sb * sc;
    q.x[i] = sa * cb * cc - ca * sb * sc;
    q.y[i] = ca * cb * sc - sa * sb * cc;
    q.z[i] = ca * sb * cc + sa * cb * sc;
  }
}

void quaternionsToXzy(const QuaternionColumns& q, double* alpha, double* beta, double* gamma, std::vector<double>& scratch) {
  const int n = q.size();
  scratch.resize(static_cast<size_t>(6) * n);
  double* ya = scratch.data();  // atan2 arguments: (ya, xa) → α, (yb, xb) → β, (yc, xc) → γ
  double* xa = ya + n;
  double* yb = xa + n;
  double* xb = yb + n;
  double* yc = xb + n;
  double* xc = yc + n;
  // The entries of R = Rx(α)·Rz(β)·Ry(γ) that carry the angles: R01 = −sin β, R21/R11 = tan α
  // (times cos β), R02/R00 = tan γ (times cos β).
  for (int i = 0; i < n; ++i) {
    const double w = q.w[i], x = q.x[i], y = q.y[i], z = q.z[i];
    const double R00 = 1.0 - 2.0 * (y * y + z * z), R01 = 2.0 * (x * y - w * z), R02 = 2.0 * (x * z + w * y);
    const double R11 = 1.0 - 2.0 * (x * x + z * z), R21 = 2.0 * (y * z + w * x);
    ya[i] = R21, xa[i] = R11;
    yb[i] = -R01, xb[i] = std::sqrt(R00 * R00 + R02 * R02);
    yc[i] = R02, xc[i] = R00;
  }
  converters::atan2Batch(ya, xa, alpha, n);
  converters::atan2Batch(yb, xb, beta, n);
  converters::atan2Batch(yc, xc, gamma, n);
  constexpr double kNearLock = 1e-3;  // cos β: below it γ's formula would lose > 3 digits
  for (int i = 0; i < n; ++i)
    if (xb[i] < kNearLock) alpha[i] = beta[i] = gamma[i] = std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mmmsim::adapt

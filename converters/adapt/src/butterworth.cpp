#include "butterworth.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>

#include "mmmsim/converters/adapt/capture_filter.hpp"

namespace mmmsim::adapt {
namespace detail {
namespace {

void checkDesign(int order, double cutoff_hz, double rate_hz) {
  if (order < 1 || order > 16) throw std::invalid_argument("Butterworth order " + std::to_string(order) + " is outside 1…16");
  if (!std::isfinite(rate_hz) || rate_hz <= 0) throw std::invalid_argument("sample rate " + std::to_string(rate_hz) + " Hz is not positive");
  if (!std::isfinite(cutoff_hz) || cutoff_hz <= 0 || cutoff_hz >= 0.5 * rate_hz)
    throw std::invalid_argument("cutoff " + std::to_string(cutoff_hz) + " Hz is not inside (0, " +
                                std::to_string(0.5 * rate_hz) + ") Hz, the Nyquist frequency of " +
                                std::to_string(rate_hz) + " Hz");
}

// Sections of the analog prototype with cutoff W (pre-warped: W = tan(π f / rate)), mapped by
// s = (1 − z⁻¹)/(1 + z⁻¹). Pairs: W² / (s² + d·W·s + W²), d = 2 sin(π(2k+1)/(2N)); odd order adds
// W / (s + W). Every section has unit gain at DC (z = 1 ⇔ s = 0).
SosFilter sectionsForWarpedCutoff(int order, double W) {
  SosFilter f;
  f.order = order;
  const double W2 = W * W;
  for (int k = 0; k < order / 2; ++k) {
    const double d = 2.0 * std::sin(M_PI * (2 * k + 1) / (2.0 * order));
    const double a0 = 1.0 + d * W + W2;
    Biquad s;
    s.b0 = W2 / a0;
    s.b1 = 2.0 * W2 / a0;
    s.b2 = W2 / a0;
    s.a1 = 2.0 * (W2 - 1.0) / a0;
    s.a2 = (1.0 - d * W + W2) / a0;
    f.sections.push_back(s);
  }
  if (order % 2 == 1) {
    const double a0 = 1.0 + W;
    Biquad s;
    s.b0 = W / a0;
    s.b1 = W / a0;
    s.a1 = (W - 1.0) / a0;
    f.sections.push_back(s);
  }
  // Slowest pole: the largest root magnitude of z² + a1·z + a2 over the sections.
  double r_max = 0;
  for (const Biquad& s : f.sections) {
    const std::complex<double> root = std::sqrt(std::complex<double>(s.a1 * s.a1 - 4.0 * s.a2, 0.0));
    r_max = std::max({r_max, std::abs(0.5 * (-s.a1 + root)), std::abs(0.5 * (-s.a1 - root))});
  }
  const double settle = r_max > 0 ? std::log(1e4) / -std::log(r_max) : 0.0;
  f.settle_samples = std::isfinite(settle) ? static_cast<int>(std::min(std::ceil(settle), 1e9)) : 1000000000;
  return f;
}

// One pass of the cascade over L interleaved signals e[i·L + lane], i < n, in place,
// either direction, transposed direct form II, each lane starting from the steady state for a
// constant input equal to its first sample of the pass. The lanes are independent recurrences the
// compiler runs side by side (SIMD), which hides the latency of each.
template <int L>
void cascadePass(const SosFilter& filter, double* e, int n, bool backward) {
  const int first = backward ? n - 1 : 0;
  const int step = backward ? -L : L;
  double level[L];  // the steady-state input seen by the current section
  for (int l = 0; l < L; ++l) level[l] = e[first * L + l];
  for (const Biquad& s : filter.sections) {
    const double gain = (s.b0 + s.b1 + s.b2) / (1.0 + s.a1 + s.a2);
    const double b0 = s.b0, b1 = s.b1, b2 = s.b2, a1 = s.a1, a2 = s.a2;
    double z1[L], z2[L];
    for (int l = 0; l < L; ++l) {
      const double y_ss = gain * level[l];
      z1[l] = y_ss - b0 * level[l];
      z2[l] = b2 * level[l] - a2 * y_ss;
      level[l] = y_ss;
    }
    double* p = e + first * L;
    for (int i = 0; i < n; ++i, p += step) {
      for (int l = 0; l < L; ++l) {
        const double in = p[l];
        const double y = b0 * in + z1[l];
        z1[l] = b1 * in - a1 * y + z2[l];
        z2[l] = b2 * in - a2 * y;
        p[l] = y;
      }
    }
  }
}

}  // namespace

SosFilter designZeroPhaseLowpass(int order, double zero_phase_cutoff_hz, double rate_hz) {
  checkDesign(order, zero_phase_cutoff_hz, rate_hz);
  // |H|² of the double pass = 1 / (1 + (Ω/W)^(2N)) = 1/√2  ⇔  Ω/W = (√2 − 1)^(1/(2N)).
  const double correction = std::pow(std::sqrt(2.0) - 1.0, 1.0 / (2.0 * order));
  return sectionsForWarpedCutoff(order, std::tan(M_PI * zero_phase_cutoff_hz / rate_hz) / correction);
}

int SosFilter::padFor(int n) const { return std::max(minPad(), std::min(settle_samples, n - 1)); }

namespace {

template <int L>
void filtfiltLanes(const SosFilter& filter, double* const* x, int count, int n, std::vector<double>& scratch) {
  const int pad = filter.padFor(n);
  const int total = n + 2 * pad;
  scratch.resize(static_cast<size_t>(total) * L);
  double* e = scratch.data();
  for (int l = 0; l < L; ++l) {
    const double* v = x[std::min(l, count - 1)];  // unused lanes repeat the last signal
    for (int i = 0; i < pad; ++i) e[i * L + l] = 2.0 * v[0] - v[pad - i];
    for (int i = 0; i < n; ++i) e[(pad + i) * L + l] = v[i];
    for (int i = 0; i < pad; ++i) e[(pad + n + i) * L + l] = 2.0 * v[n - 1] - v[n - 2 - i];
  }
  cascadePass<L>(filter, e, total, /*backward=*/false);
  cascadePass<L>(filter, e, total, /*backward=*/true);
  for (int l = 0; l < count; ++l)
    for (int i = 0; i < n; ++i) x[l][i] = e[(pad + i) * L + l];
}

}  // namespace

void filtfiltInPlace(const SosFilter& filter, double* const* x, int count, int n, std::vector<double>& scratch) {
  if (count < 1 || count > kLanes) throw std::invalid_argument("filtfiltInPlace: 1…4 signals at a time");
  if (n < filter.minFrames())
    throw std::invalid_argument("zero-phase filter of order " + std::to_string(filter.order) + " needs at least " +
                                std::to_string(filter.minFrames()) + " samples, got " + std::to_string(n));
  if (count == 1) return filtfiltLanes<1>(filter, x, count, n, scratch);
  filtfiltLanes<kLanes>(filter, x, count, n, scratch);
}

}  // namespace detail

std::vector<double> filtfilt(const std::vector<double>& x, double rate_hz, double cutoff_hz, int order) {
  const detail::SosFilter filter = detail::designZeroPhaseLowpass(order, cutoff_hz, rate_hz);
  std::vector<double> y = x, scratch;
  double* signal = y.data();
  detail::filtfiltInPlace(filter, &signal, 1, static_cast<int>(y.size()), scratch);
  return y;
}

}  // namespace mmmsim::adapt

#pragma once
// Digital Butterworth low-pass as second-order sections (biquads), designed by the bilinear
// transform with pre-warping, and its zero-phase (forward–backward) application. Private to
// mmmsim_adapt; the public entry point is filtfilt() in capture_filter.hpp.
#include <vector>

namespace mmmsim::adapt::detail {

/// y[n] = b0·x[n] + b1·x[n−1] + b2·x[n−2] − a1·y[n−1] − a2·y[n−2] (a0 normalised to 1).
/// A first-order section has b2 = a2 = 0.
struct Biquad {
  double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0;
};

/// A low-pass as a cascade of sections, each with unit gain at DC.
struct SosFilter {
  std::vector<Biquad> sections;
  int order = 0;
  /// Samples in which the slowest pole's transient decays to 1e-4 (9.2 time constants): the
  /// padding wanted at each end, so that the start-up transient has died out where the data begin.
  int settle_samples = 0;
  /// scipy.signal.sosfiltfilt's default padding, 3 × the taps of the equivalent single transfer
  /// function = 3 · (order + 1): the least padding accepted.
  int minPad() const { return 3 * (order + 1); }
  /// Fewest samples the zero-phase filter accepts: one more than minPad() (odd reflection about
  /// the end sample needs pad further samples).
  int minFrames() const { return minPad() + 1; }
  /// Padding used for n samples: settle_samples, but at least minPad() and at most n − 1.
  int padFor(int n) const;
};

/// Butterworth low-pass (order 1…16) whose FORWARD–BACKWARD response (|H_pass|², the zero-phase
/// magnitude) has its −3 dB point (1/√2) at
/// `zero_phase_cutoff_hz`: the single-pass analog cutoff is raised by (√2 − 1)^(−1/(2·order))
/// after pre-warping (Winter's correction for the double pass), so the response at the cutoff
/// is exactly 1/√2 after the bilinear transform. Throws std::invalid_argument for an order outside
/// 1…16 or a cutoff outside (0, rate_hz / 2).
SosFilter designZeroPhaseLowpass(int order, double zero_phase_cutoff_hz, double rate_hz);

/// Signals filtered side by side by filtfiltInPlace (interleaved, so the compiler runs the
/// recurrences in SIMD lanes).
inline constexpr int kLanes = 4;

/// Zero-phase filtering in place of `count` (1…kLanes) signals x[0][0..n), …, each as
/// scipy.signal.sosfiltfilt(padtype='odd', padlen = padFor(n)): odd reflection padding at both
/// ends, steady-state initial conditions scaled by the first sample of each pass, forward pass,
/// backward pass. Throws std::invalid_argument when n < minFrames(). `scratch` is resized to
/// kLanes·(n + 2·padFor(n)) and reused between calls.
void filtfiltInPlace(const SosFilter& filter, double* const* x, int count, int n, std::vector<double>& scratch);

}  // namespace mmmsim::adapt::detail

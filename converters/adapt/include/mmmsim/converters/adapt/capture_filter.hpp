#pragma once
// Stage 1 of `mmmsim adapt`: the capture-noise filter. A zero-phase (forward–backward)
// Butterworth low-pass over a whole motion, with rotations filtered as rotations.
//
// Cutoff convention: `cutoff_hz` is the −3 dB point (|H| = 1/√2) of the ZERO-PHASE response,
// i.e. of the two passes together. Each single pass is a Butterworth of `order` whose analog
// cutoff is raised by (√2 − 1)^(−1/(2·order)) after pre-warping (Winter's correction for the
// double pass; ×1.247 for order 2), so a 6 Hz filter passes 6 Hz at 0.707. The zero-phase
// magnitude is |H(f)| = 1 / (1 + (√2 − 1)·(tan(πf/fs) / tan(πfc/fs))^(2·order)) — e.g. for order 2:
// 0.975 at fc/2, 0.029 at 3·fc; for order 4: 0.998 at fc/2, 0.0004 at 3·fc.
//
// Per joint kind (taken from the layout's JointSpecs, so any layout works; the MMM is the target):
// - translations (mm): filtered as they are;
// - 3-DoF rotations (root, SB, VC7, P, VT6, LSC, LS, RSC, RS, LH, LA, RH, RA: X'Z'Y'): composed
//   to unit quaternions, made sign-continuous (q ≡ −q), the four components filtered, normalised,
//   decomposed back (X'Z'Y': the batched kernel of euler_quaternion.hpp; near gimbal lock and for
//   other sequences core's decomposeEuler), and of the two Euler solutions (and their 2π
//   representatives) the one nearest the ORIGINAL frame's angles taken — the output never jumps
//   by 2π where the input did not. Where the rotation changed by < 1e-12 rad the original angles
//   are kept; at exact gimbal lock the original's first angle is kept and the rest moved to the last;
// - 1- and 2-DoF rotations (knees α, elbows (α, β), wrists (α, γ)): each angle unwrapped
//   (np.unwrap), filtered, and moved by the multiple of 2π that brings it nearest the original.
//
// Edges: odd reflection padding (the end value and slope carry on) and steady-state initial
// conditions, as scipy.signal.sosfiltfilt(padtype='odd'), but padlen = the samples in which the
// filter's slowest transient decays to 1e-4 (9.2 time constants; 28 frames for 6 Hz at 100 Hz,
// order 2) instead of scipy's 3·(order + 1), bounded by frames − 1: a ramp then passes to within
// 1e-4 of its start-up lag up to the ends (scipy's default: the whole lag at the ends). A motion needs at least 3·(order + 1) + 1 frames (scipy's minimum).
#include <string>
#include <utility>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::adapt {

struct FilterOptions {
  double cutoff_hz = 6.0;  ///< −3 dB point of the zero-phase response; 0 = off (output == input, bit for bit)
  int order = 2;           ///< Butterworth order of one pass, 1…16 (forward–backward doubles the attenuation)
};

struct FilterReport {
  bool applied = false;
  double cutoff_hz = 0, sample_rate_hz = 0;
  int order = 0;
  int frames = 0;
  int frames_changed = 0;  ///< frames where some joint moved by > 1e-9 (rad or mm)
  int pad_frames = 0;      ///< odd-reflection padding used at each end [frames] (0 when not applied)
  /// Per joint of the layout (its name, e.g. "LS"), in layout order: the largest change over all
  /// frames of its rotation [rad] (angle of R_inᵀ·R_out, the free angles composed in the joint's
  /// Euler sequence), or of its translation [mm] (Euclidean norm) for translation joints.
  std::vector<std::pair<std::string, double>> max_change_per_joint;
};

/// Zero-phase low-pass of a motion (made for mmmLayout(); any layout works, see above). Throws
/// mmmsim::InputError when the timestamps are irregular (timingOf(...).regular false; the message
/// gives the median step and the worst one), when there are too few frames for the padding (it says
/// how many are needed) or when a value is not finite (frame and component named), and
/// mmmsim::UsageError when cutoff_hz is negative, non-finite or ≥ the Nyquist frequency (both
/// numbers given) or the order is outside 1…16. cutoff_hz == 0 returns the input unchanged.
Motion filterMmmMotion(const Motion& mmm, const FilterOptions& options, FilterReport* report = nullptr);

/// Zero-phase Butterworth low-pass of one signal sampled at rate_hz (forward–backward, edge handling by
/// odd reflection padding and steady-state initial conditions, like scipy.signal.filtfilt with
/// padtype='odd', padding as above); cutoff_hz is the zero-phase −3 dB point as above. Throws std::invalid_argument
/// for an order outside 1…16, a cutoff outside (0, rate_hz/2), or fewer than 3·(order + 1) + 1 samples.
std::vector<double> filtfilt(const std::vector<double>& x, double rate_hz, double cutoff_hz, int order);

}  // namespace mmmsim::adapt

#pragma once
// f1: the seed's markerless human motion capture model (HMC, 14 DoF) ↔ the MMM (52 DoF).
//
//   f1:  (tBT θBT θLS θLE θRS θRE) → (tBT θBT 0₁₅ θLS θLE 0₆ θRS θRE 0₁₇)
//
// exactly as the seed (cases 1 and 2: reorder, zero-fill); the scalar HMC elbow becomes the MMM
// elbow α. The projection MMM → HMC keeps what the HMC can express: the effective torso rotation
// R_root·R_P·R_VT6 and the effective shoulder rotations R_SC·R_S (case 5), re-decomposed in
// X'Z'Y' (case 4), and the elbow α; the root translation is kept as the base translation.
// Translations in mm, angles in rad.
#include <array>

#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::converters {

inline constexpr int kHmcDof = 14;
inline constexpr int kMmmDof = 52;

/// f1 for one frame. `hmc` has 14 values in hmcLayout() order, `mmm` receives 52 (mmmLayout()).
void hmcToMmm(const double* hmc, double* mmm);
/// f1 for a motion in hmcLayout(); keeps the timestamps. Throws std::invalid_argument for another layout.
Motion hmcToMmm(const Motion& hmc);

/// Ranges used to choose between the two X'Z'Y' solutions of each re-decomposed rotation, in
/// hmcLayout() order (14; translations ignored). Default: unlimited. `mmmProjectionRanges()`
/// can hold the MMM shoulder limits (see mmm_ranges.hpp).
using HmcRanges = std::array<AngleRange, kHmcDof>;

/// Projection MMM → HMC for one frame. Each re-decomposed rotation has two solutions: the one
/// within `ranges` is taken, then the one nearer `previous_hmc` (if given) or nearer zero; angles
/// are unwrapped against the reference, so a continuous motion stays continuous.
/// f1 followed by the projection returns the HMC input exactly (rotations to rounding) and the
/// same angles whenever the input is the preferred solution by that rule.
void mmmToHmc(const double* mmm, double* hmc, const HmcRanges& ranges, const double* previous_hmc);
/// Projection of a motion in mmmLayout(), each frame continuous with the one before.
Motion mmmToHmc(const Motion& mmm, const HmcRanges& ranges);

}  // namespace mmmsim::converters

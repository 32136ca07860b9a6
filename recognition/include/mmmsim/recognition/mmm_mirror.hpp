#pragma once
// MMM → MMM with left and right exchanged (the mirror image in the subject's sagittal plane
// x = 0). Every MMM joint frame is world-aligned in the zero pose (SPEC §1), so the mirror of a
// joint rotation Rx(α)·Rz(β)·Ry(γ) is Rx(α)·Rz(−β)·Ry(−γ): the x (flexion) angle is kept, the z
// and y angles change sign, and left and right joints exchange their values. The root translation
// x changes sign. A left-handed wave becomes a right-handed one. Exact: mirroring twice returns
// the input bit for bit.
#include "mmmsim/core/motion.hpp"

namespace mmmsim::recognition {

/// One frame in mmmLayout() order (52 values) into `out` (may not alias `mmm`).
void mirrorMmmFrame(const double* mmm, double* out);
/// A motion in mmmLayout(); throws InputError for another layout.
Motion mirrorMmm(const Motion& mmm);

}  // namespace mmmsim::recognition

#pragma once
// Column-wise X'Z'Y' Euler angles ↔ unit quaternions for whole motions: the hot path of the capture
// filter (13 joints × every frame). The trigonometry runs in batches (converters::sinCosBatch,
// atan2Batch: libmvec where available). Core's composeEuler / decomposeEuler (kXZY) stay the
// reference; these compute the same rotations up to rounding (tested against them).
#include <vector>

namespace mmmsim::adapt {

/// n unit quaternions as four columns (w, x, y, z).
struct QuaternionColumns {
  std::vector<double> w, x, y, z;
  void resize(int n);
  int size() const { return static_cast<int>(w.size()); }
};

/// q[i] = the quaternion of Rx(α[i])·Rz(β[i])·Ry(γ[i]) [rad] (= composeEuler(kXZY, …)), w ≥ 0 not
/// enforced. Resizes q to n; `scratch` is reused between calls.
void xzyToQuaternions(const double* alpha, const double* beta, const double* gamma, int n, QuaternionColumns& q,
                      std::vector<double>& scratch);

/// The X'Z'Y' angles of the unit quaternions q (β ∈ [−π/2, π/2], α, γ ∈ [−π, π]): decomposeEuler's
/// solution[0]; its solution[1] is (α + π, π − β, γ + π) wrapped. Near gimbal lock (cos β < 1e-3,
/// where the direct formula γ = atan2(R02, R00) loses digits) all three are NaN: use core's
/// decomposeEuler there. Elsewhere the angles recompose to q and match core's within
/// 1e-13 + 1e-15 / cos β rad (≤ 1.1e-12; α and γ alone are ill-conditioned near lock anyway). The output arrays hold q.size() values.
void quaternionsToXzy(const QuaternionColumns& q, double* alpha, double* beta, double* gamma, std::vector<double>& scratch);

}  // namespace mmmsim::adapt

#pragma once
// Batched sin/cos and atan2 for the per-frame hot paths (f2 needs 27 sines and cosines and 21
// arc tangents per frame; one at a time they were half of its run time). On x86-64 they call
// glibc's vector math library (libmvec: 4 lanes with AVX2, else 2 with SSE2), chosen once at
// run time from the CPU; elsewhere they loop over the scalar functions. The environment variable
// MMMSIM_VECTOR_MATH=sse2|scalar selects a slower path (scalar: the same results on every machine).
//
// Accuracy: libmvec's documented bound is 4 ulp (the scalar functions: 1 ulp), so results can
// differ from std::sin / std::atan2 in the last bits, and between CPUs with and without AVX2.
// Special values follow the scalar functions: NaN in, NaN out; atan2(±0, −x) = ±π.
namespace mmmsim::converters {

/// s[i] = sin(x[i]), c[i] = cos(x[i]) for i < n. The arrays must not overlap.
void sinCosBatch(const double* x, double* s, double* c, int n);

/// out[i] = atan2(y[i], x[i]) for i < n, in [−π, π]. `out` may alias neither input.
void atan2Batch(const double* y, const double* x, double* out, int n);

/// Which implementation the batch functions use in this process: "avx2", "sse2" or "scalar".
const char* vectorMathBackend();

}  // namespace mmmsim::converters

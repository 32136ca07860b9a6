#include "mmmsim/converters/vector_math.hpp"

#include <cmath>
#include <cstdlib>
#include <cstring>

#if defined(__x86_64__) && defined(MMMSIM_HAVE_LIBMVEC)
#include <immintrin.h>

// libmvec's entry points, named by the x86-64 vector function ABI (b = SSE2, d = AVX2;
// N2/N4 = lanes; v = one vector argument). glibc ≥ 2.22 (sin, cos), ≥ 2.35 (atan2).
extern "C" {
__m128d _ZGVbN2v_sin(__m128d);
__m128d _ZGVbN2v_cos(__m128d);
__m128d _ZGVbN2vv_atan2(__m128d, __m128d);
__m256d _ZGVdN4v_sin(__m256d);
__m256d _ZGVdN4v_cos(__m256d);
__m256d _ZGVdN4vv_atan2(__m256d, __m256d);
}
#define MMMSIM_VECTOR_MATH 1
#endif

namespace mmmsim::converters {
namespace {

void sinCosScalar(const double* x, double* s, double* c, int n) {
  for (int i = 0; i < n; ++i) ::sincos(x[i], &s[i], &c[i]);
}
void atan2Scalar(const double* y, const double* x, double* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = std::atan2(y[i], x[i]);
}

#ifdef MMMSIM_VECTOR_MATH
// The tail of a batch goes through a padded copy so every call is a full vector (the padding
// lanes compute sin(0) and atan2(0, 1), harmless).
template <int L>
struct Tail {
  double a[L] = {}, b[L] = {}, r[L] = {}, r2[L] = {};
};

__attribute__((target("avx2"))) void sinCosAvx2(const double* x, double* s, double* c, int n) {
  int i = 0;
  for (; i + 4 <= n; i += 4) {
    const __m256d v = _mm256_loadu_pd(x + i);
    _mm256_storeu_pd(s + i, _ZGVdN4v_sin(v));
    _mm256_storeu_pd(c + i, _ZGVdN4v_cos(v));
  }
  if (i == n) return;
  Tail<4> t;
  for (int k = 0; k < n - i; ++k) t.a[k] = x[i + k];
  const __m256d v = _mm256_loadu_pd(t.a);
  _mm256_storeu_pd(t.r, _ZGVdN4v_sin(v));
  _mm256_storeu_pd(t.r2, _ZGVdN4v_cos(v));
  for (int k = 0; k < n - i; ++k) s[i + k] = t.r[k], c[i + k] = t.r2[k];
}

__attribute__((target("avx2"))) void atan2Avx2(const double* y, const double* x, double* out, int n) {
  int i = 0;
  for (; i + 4 <= n; i += 4) _mm256_storeu_pd(out + i, _ZGVdN4vv_atan2(_mm256_loadu_pd(y + i), _mm256_loadu_pd(x + i)));
  if (i == n) return;
  Tail<4> t;
  for (int k = 0; k < 4; ++k) t.b[k] = 1.0;
  for (int k = 0; k < n - i; ++k) t.a[k] = y[i + k], t.b[k] = x[i + k];
  _mm256_storeu_pd(t.r, _ZGVdN4vv_atan2(_mm256_loadu_pd(t.a), _mm256_loadu_pd(t.b)));
  for (int k = 0; k < n - i; ++k) out[i + k] = t.r[k];
}

void sinCosSse2(const double* x, double* s, double* c, int n) {
  int i = 0;
  for (; i + 2 <= n; i += 2) {
    const __m128d v = _mm_loadu_pd(x + i);
    _mm_storeu_pd(s + i, _ZGVbN2v_sin(v));
    _mm_storeu_pd(c + i, _ZGVbN2v_cos(v));
  }
  if (i < n) sinCosScalar(x + i, s + i, c + i, 1);
}

void atan2Sse2(const double* y, const double* x, double* out, int n) {
  int i = 0;
  for (; i + 2 <= n; i += 2) _mm_storeu_pd(out + i, _ZGVbN2vv_atan2(_mm_loadu_pd(y + i), _mm_loadu_pd(x + i)));
  if (i < n) atan2Scalar(y + i, x + i, out + i, 1);
}
#endif

struct Backend {
  void (*sin_cos)(const double*, double*, double*, int);
  void (*atan2)(const double*, const double*, double*, int);
  const char* name;
};

// The best one for this CPU, or the one named by MMMSIM_VECTOR_MATH (a slower one, e.g. for
// results that are the same on every machine, or to test every path on one machine).
const Backend& backend() {
  static const Backend b = [] {
    const Backend scalar{sinCosScalar, atan2Scalar, "scalar"};
    const char* wanted = std::getenv("MMMSIM_VECTOR_MATH");
    if (wanted && std::strcmp(wanted, "scalar") == 0) return scalar;
#ifdef MMMSIM_VECTOR_MATH
    const Backend sse2{sinCosSse2, atan2Sse2, "sse2"};
    if (wanted && std::strcmp(wanted, "sse2") == 0) return sse2;
    __builtin_cpu_init();  // needed if this first runs from a static constructor
    if (__builtin_cpu_supports("avx2")) return Backend{sinCosAvx2, atan2Avx2, "avx2"};
    return sse2;
#else
    return scalar;
#endif
  }();
  return b;
}

}  // namespace

void sinCosBatch(const double* x, double* s, double* c, int n) { backend().sin_cos(x, s, c, n); }
void atan2Batch(const double* y, const double* x, double* out, int n) { backend().atan2(y, x, out, n); }
const char* vectorMathBackend() { return backend().name; }

}  // namespace mmmsim::converters

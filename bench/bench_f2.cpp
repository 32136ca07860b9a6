// f2 whole-body throughput (MMM 52 → ARMAR-III 27 per frame) against a same-run baseline: one
// 3×3 rotation decomposition (core's decomposeEuler, X'Z'Y', both solutions) per iteration.
// items_per_second = frames/s (f2) or decompositions/s (baseline), one core.
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <vector>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "retarget_fixtures.hpp"  // tests/

namespace {

using namespace mmmsim;
using namespace mmmsim::converters;

constexpr int kFrames = 4096;

using test::kinematicArmar3;
using test::kinematicMmm;

std::vector<double> randomMmmFrames() {
  std::mt19937_64 rng(1);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> frames(static_cast<size_t>(kFrames) * 52);
  for (double& v : frames) v = 0.8 * u(rng);
  return frames;
}

// A smooth whole-body motion at 100 Hz: every value a slow sinusoid (±0.8 rad, ±1 m), as real
// motions are continuous (the continuity rule then sees near neighbours).
std::vector<double> smoothMmmFrames() {
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> phase(52), freq(52);
  for (int j = 0; j < 52; ++j) phase[j] = 6.3 * u(rng), freq[j] = 0.2 + 1.5 * u(rng);
  std::vector<double> frames(static_cast<size_t>(kFrames) * 52);
  for (int f = 0; f < kFrames; ++f)
    for (int j = 0; j < 52; ++j)
      frames[static_cast<size_t>(f) * 52 + j] = (j < 3 ? 1000.0 : 0.8) * std::sin(freq[j] * 0.01 * f + phase[j]);
  return frames;
}

void BM_Baseline_DecomposeEuler(benchmark::State& state) {
  std::mt19937_64 rng(2);
  std::normal_distribution<double> n(0.0, 1.0);
  std::vector<Eigen::Matrix3d> R(kFrames);
  for (auto& r : R) r = Eigen::Quaterniond(n(rng), n(rng), n(rng), n(rng)).normalized().toRotationMatrix();
  size_t i = 0;
  for (auto _ : state) {
    EulerSolutions s = decomposeEuler(kXZY, R[i]);
    benchmark::DoNotOptimize(s);
    i = (i + 1) % kFrames;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_Baseline_DecomposeEuler);

void runF2(benchmark::State& state, const std::vector<double>& frames) {
  const MmmToArmar f2(kinematicArmar3());
  double out[2][kArmarDof] = {};
  F2Flags flags;
  size_t i = 0;
  for (auto _ : state) {
    // Continuity with the previous output, as in a real motion.
    f2.convert(&frames[i * 52], out[i & 1], flags, out[(i + 1) & 1]);
    benchmark::DoNotOptimize(out);
    benchmark::DoNotOptimize(flags);
    i = (i + 1) % kFrames;
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_F2_MmmToArmar_SmoothMotion(benchmark::State& state) { runF2(state, smoothMmmFrames()); }
BENCHMARK(BM_F2_MmmToArmar_SmoothMotion);

// Worst case for the solution choice: every frame unrelated to the previous one.
void BM_F2_MmmToArmar_RandomFrames(benchmark::State& state) { runF2(state, randomMmmFrames()); }
BENCHMARK(BM_F2_MmmToArmar_RandomFrames);

void BM_F2_ArmarToMmm(benchmark::State& state) {
  const ArmarToMmm inverse(kinematicArmar3(), kinematicMmm());
  const MmmToArmar f2(kinematicArmar3());
  const std::vector<double> mmm = randomMmmFrames();
  std::vector<double> armar(static_cast<size_t>(kFrames) * kArmarDof);
  F2Flags flags;
  for (int i = 0; i < kFrames; ++i) f2.convert(&mmm[static_cast<size_t>(i) * 52], &armar[static_cast<size_t>(i) * kArmarDof], flags, nullptr);
  double out[52];
  size_t i = 0;
  for (auto _ : state) {
    inverse.convert(&armar[i * kArmarDof], out, nullptr);
    benchmark::DoNotOptimize(out);
    i = (i + 1) % kFrames;
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_F2_ArmarToMmm);

}  // namespace

BENCHMARK_MAIN();

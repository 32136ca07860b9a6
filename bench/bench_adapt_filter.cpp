// The capture-noise filter of `mmmsim adapt` on a 10-minute 100 Hz MMM motion (60,000 frames ×
// 52 DoF), against same-run baselines: a copy of the motion (allocation and page faults of the
// output, which the filter cannot avoid), a copy of the frames into columns, and filtfilt() alone over the 65 scalar channels the filter runs (3 translations,
// 13 × 4 quaternion components, 10 hinge angles): the rest is the Euler ↔ quaternion conversion.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <random>

#include "mmmsim/converters/adapt/capture_filter.hpp"

namespace {

const mmmsim::Motion& sampleMotion() {
  static const mmmsim::Motion motion = [] {
    const int frames = 60000;
    const double rate_hz = 100.0;
    mmmsim::Motion m(mmmsim::mmmLayout(), frames);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> freq(0.1, 2.0), amp(0.1, 1.0), phase(0, 6.28);
    std::normal_distribution<double> noise(0.0, 0.01);
    for (int i = 0; i < m.dof(); ++i) {
      const double f = freq(rng), a = amp(rng), p = phase(rng);
      const double scale = m.layout->componentKind(i) == mmmsim::JointKind::Translation ? 500.0 : 1.0;
      for (int k = 0; k < frames; ++k) m.frames(k, i) = scale * (a * std::sin(6.283185307 * f * k / rate_hz + p) + noise(rng));
    }
    for (int k = 0; k < frames; ++k) m.timestamps_ms[k] = 10.0 * k;
    return m;
  }();
  return motion;
}

void BM_Baseline_CopyOfTheMotion(benchmark::State& state) {
  const mmmsim::Motion& m = sampleMotion();
  for (auto _ : state) {
    mmmsim::Motion copy = m;  // what any filter must do at least: a new 25 MB motion
    benchmark::DoNotOptimize(copy.frames.data());
  }
  state.SetItemsProcessed(state.iterations() * m.frameCount());
}
BENCHMARK(BM_Baseline_CopyOfTheMotion)->Unit(benchmark::kMillisecond);

void BM_Baseline_CopyToColumns(benchmark::State& state) {
  const mmmsim::Motion& m = sampleMotion();
  Eigen::MatrixXd columns(m.frameCount(), m.dof());
  for (auto _ : state) {
    columns = m.frames;  // row-major → column-major
    benchmark::DoNotOptimize(columns.data());
  }
  state.SetItemsProcessed(state.iterations() * m.frameCount());
}
BENCHMARK(BM_Baseline_CopyToColumns)->Unit(benchmark::kMillisecond);

void BM_Baseline_FiltfiltOf65Channels(benchmark::State& state) {
  const mmmsim::Motion& m = sampleMotion();
  std::vector<double> column(static_cast<size_t>(m.frameCount()));
  for (int k = 0; k < m.frameCount(); ++k) column[k] = m.frames(k, 5);
  for (auto _ : state) {
    for (int c = 0; c < 65; ++c) {
      std::vector<double> y = mmmsim::adapt::filtfilt(column, 100.0, 6.0, 2);
      benchmark::DoNotOptimize(y.data());
    }
  }
  state.SetItemsProcessed(state.iterations() * m.frameCount());
}
BENCHMARK(BM_Baseline_FiltfiltOf65Channels)->Unit(benchmark::kMillisecond);

void BM_FilterMmmMotion(benchmark::State& state) {
  const mmmsim::Motion& m = sampleMotion();
  const mmmsim::adapt::FilterOptions options{6.0, static_cast<int>(state.range(0))};
  for (auto _ : state) {
    mmmsim::adapt::FilterReport report;
    mmmsim::Motion out = mmmsim::adapt::filterMmmMotion(m, options, &report);
    benchmark::DoNotOptimize(out.frames.data());
  }
  state.SetItemsProcessed(state.iterations() * m.frameCount());
}
BENCHMARK(BM_FilterMmmMotion)->Arg(2)->Arg(4)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

// The timing stage of `mmmsim adapt` (converters/adapt) on a 10-minute 100 Hz trajectory of
// ARMAR-III's size (60 000 frames × 27 joints, 1 rad/s, 10 rad/s²), against a plain pass of the
// checker's finite-difference velocities and accelerations over the same matrix, same run.
//
// BM_Baseline_FiniteDifferences: every |Δq|/dt and |v1 − v0|/(½(dt0+dt1)), their maxima (no early exit).
// BM_Stretch_WithinLimits: retimeStretch on a path that already meets the limits (returned unchanged).
// BM_Stretch_TooFast: retimeStretch on random sums of sinusoids peaking at ~1.6 rad/s (re-timed).
// BM_Keep_TooFast: smoothKeep on the same too-fast path (bounds ±2 rad).
// BM_Keep_Spikes: smoothKeep on the within-limits path with 200 noise spikes (sparse violations).
// Counters: frames/s (input frames, CPU time) and "x_baseline": CPU time per run / the baseline's.
#include <benchmark/benchmark.h>

#include <cmath>
#include <ctime>
#include <random>

#include "mmmsim/converters/adapt/limit_smoother.hpp"
#include "mmmsim/converters/adapt/time_parameterization.hpp"

namespace {

using namespace mmmsim::adapt;

constexpr int kFrames = 60000, kJoints = 27;
constexpr double kStepMs = 10.0;

PathMatrix sinusoids(double peak_speed, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0, 1);
  PathMatrix q(kFrames, kJoints);
  for (int j = 0; j < kJoints; ++j) {
    const double f1 = 0.05 + 0.4 * unit(rng), f2 = 0.1 + 0.6 * unit(rng), p1 = 6 * unit(rng), p2 = 6 * unit(rng);
    const double gain = peak_speed * (0.4 + 0.6 * unit(rng)) / (2 * M_PI * (f1 + 0.5 * f2));
    for (int k = 0; k < kFrames; ++k) {
      const double t = k * kStepMs * 1e-3;
      q(k, j) = gain * (std::sin(2 * M_PI * f1 * t + p1) + 0.5 * std::sin(2 * M_PI * f2 * t + p2));
    }
  }
  return q;
}

struct Fixture {
  std::vector<double> t_ms;
  PathMatrix within, too_fast, spikes;
  RateLimits limits{Eigen::VectorXd::Constant(kJoints, 1.0), Eigen::VectorXd::Constant(kJoints, 10.0)};
  Fixture() {
    t_ms.resize(kFrames);
    for (int k = 0; k < kFrames; ++k) t_ms[k] = k * kStepMs;
    within = sinusoids(0.6, 1);
    too_fast = sinusoids(1.6, 2);
    spikes = within;
    std::mt19937_64 rng(3);
    std::uniform_int_distribution<int> frame(0, kFrames - 1), joint(0, kJoints - 1);
    for (int i = 0; i < 200; ++i) spikes(frame(rng), joint(rng)) += 0.02;
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

double finiteDifferencePass(const PathMatrix& q, const std::vector<double>& t_ms) {
  double max_v = 0, max_a = 0;
  for (int k = 1; k < q.rows(); ++k) {
    const double dt0 = (t_ms[k] - t_ms[k - 1]) * 1e-3;
    const double dt1 = k + 1 < q.rows() ? (t_ms[k + 1] - t_ms[k]) * 1e-3 : 0;
    for (int j = 0; j < q.cols(); ++j) {
      const double v0 = (q(k, j) - q(k - 1, j)) / dt0;
      max_v = std::max(max_v, std::abs(v0));
      if (k + 1 < q.rows()) {
        const double v1 = (q(k + 1, j) - q(k, j)) / dt1;
        max_a = std::max(max_a, std::abs(v1 - v0) / (0.5 * (dt0 + dt1)));
      }
    }
  }
  return max_v + max_a;
}

double baselineSeconds() {
  static const double seconds = [] {
    const Fixture& f = fixture();
    double best = 1e30;
    for (int rep = 0; rep < 5; ++rep) {
      const std::clock_t c0 = std::clock();
      benchmark::DoNotOptimize(finiteDifferencePass(f.too_fast, f.t_ms));
      best = std::min(best, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    }
    return best;
  }();
  return seconds;
}

void counters(benchmark::State& state) {
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kFrames);
  state.counters["x_baseline"] = benchmark::Counter(baselineSeconds(), benchmark::Counter::kIsIterationInvariantRate |
                                                                           benchmark::Counter::kInvert);
}

void BM_Baseline_FiniteDifferences(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) benchmark::DoNotOptimize(finiteDifferencePass(f.too_fast, f.t_ms));
  counters(state);
}
BENCHMARK(BM_Baseline_FiniteDifferences)->Unit(benchmark::kMillisecond);

void BM_Stretch_WithinLimits(benchmark::State& state) {
  const Fixture& f = fixture();
  RetimeReport report;
  for (auto _ : state) benchmark::DoNotOptimize(retimeStretch(f.within, f.t_ms, f.limits, {}, &report));
  if (report.retimed) state.SkipWithError("the within-limits path was re-timed");
  counters(state);
}
BENCHMARK(BM_Stretch_WithinLimits)->Unit(benchmark::kMillisecond);

void BM_Stretch_TooFast(benchmark::State& state) {
  const Fixture& f = fixture();
  RetimeReport report;
  for (auto _ : state) benchmark::DoNotOptimize(retimeStretch(f.too_fast, f.t_ms, f.limits, {}, &report));
  counters(state);
  state.counters["stretch"] = report.stretch;
  state.counters["attempts"] = report.attempts;
  state.counters["grid_points"] = report.grid_points;
}
BENCHMARK(BM_Stretch_TooFast)->Unit(benchmark::kMillisecond);

void keep(benchmark::State& state, const PathMatrix& q) {
  const Fixture& f = fixture();
  const Eigen::VectorXd lower = Eigen::VectorXd::Constant(kJoints, -2), upper = Eigen::VectorXd::Constant(kJoints, 2);
  SmoothReport report;
  for (auto _ : state) benchmark::DoNotOptimize(smoothKeep(q, f.t_ms, f.limits, lower, upper, {}, &report));
  counters(state);
  double worst = 0;
  for (double d : report.max_deviation) worst = std::max(worst, d);
  state.counters["max_deviation_rad"] = worst;
  state.counters["ipm_iterations"] = report.iterations;
  state.counters["converged"] = report.converged;
}

void BM_Keep_TooFast(benchmark::State& state) { keep(state, fixture().too_fast); }
BENCHMARK(BM_Keep_TooFast)->Unit(benchmark::kMillisecond);

void BM_Keep_Spikes(benchmark::State& state) { keep(state, fixture().spikes); }
BENCHMARK(BM_Keep_Spikes)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

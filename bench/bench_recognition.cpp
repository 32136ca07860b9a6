// Action recognition: one 5 s motion against 550 nearest-neighbour templates (the generated
// library, 50 variants × 11 actions) with LB_Keogh pruning and early abandoning, the same with one
// barycentre per class, the feature conversion alone, and training. Same-run baseline: the
// exhaustive search, a full banded DTW against every template (no bound, no abandoning).
// Times are per motion (one core).
#include <benchmark/benchmark.h>

#include <limits>

#include "mmmsim/recognition/recognizer.hpp"
#include "mmmsim/scenarios/action_library.hpp"

namespace {

using namespace mmmsim;
using namespace mmmsim::recognition;

std::vector<LabelledMotion> library(std::uint64_t seed, int per_class) {
  static const std::vector<scenarios::Action> actions =
      scenarios::loadActions({MMMSIM_SOURCE_DIR "/scenarios/data", MMMSIM_SOURCE_DIR "/scenarios/actions"});
  scenarios::LibraryOptions o;
  o.seed = seed;
  o.per_class = per_class;
  std::vector<LabelledMotion> out;
  for (scenarios::LibraryItem& item : scenarios::generateActionLibrary(actions, o)) out.push_back({item.motion, item.label, item.file});
  return out;
}

const std::vector<LabelledMotion>& trainingSet() {
  static const std::vector<LabelledMotion> set = library(1, 50);
  return set;
}

// Held-out queries, each stretched to exactly 5 s (30 Hz).
const std::vector<Motion>& queries() {
  static const std::vector<Motion> q = [] {
    std::vector<Motion> out;
    for (LabelledMotion& m : library(99, 2)) {
      const double scale = 5000.0 / m.motion.durationMs();
      for (double& t : m.motion.timestamps_ms) t *= scale;
      out.push_back(std::move(m.motion));
    }
    return out;
  }();
  return q;
}

const Model& model(Method method) {
  static const Model nn = train(trainingSet(), {});
  static const Model dba = [] {
    RecognizerOptions o;
    o.method = Method::DtwBarycentre;
    return train(trainingSet(), o);
  }();
  return method == Method::DtwNearestNeighbour ? nn : dba;
}

void BM_Baseline_ExhaustiveDtw550(benchmark::State& state) {
  const Model& m = model(Method::DtwNearestNeighbour);
  const MmmToFeatures features(m.options.features);
  const std::vector<double> w = m.dimWeights();
  DtwScratch scratch;
  size_t i = 0;
  for (auto _ : state) {
    const FrameMatrix q = canonicalTrajectory(features(queries()[i]), m.options);
    double best = std::numeric_limits<double>::infinity();
    for (const Template& t : m.templates)
      best = std::min(best, dtw(q, t.values, m.options.bandFrames(), w.data(), std::numeric_limits<double>::infinity(), scratch));
    benchmark::DoNotOptimize(best);
    i = (i + 1) % queries().size();
  }
  state.counters["templates"] = static_cast<double>(m.templates.size());
}

void BM_Recognize550(benchmark::State& state) {
  const Recognizer r(model(Method::DtwNearestNeighbour));
  size_t i = 0;
  double evaluated = 0;
  for (auto _ : state) {
    const Recognition result = r.recognize(queries()[i]);
    evaluated += result.dtw_evaluated;
    benchmark::DoNotOptimize(result);
    i = (i + 1) % queries().size();
  }
  state.counters["templates"] = static_cast<double>(r.model().templates.size());
  state.counters["dtw_per_motion"] = evaluated / static_cast<double>(state.iterations());
}

void BM_RecognizeBarycentre(benchmark::State& state) {
  const Recognizer r(model(Method::DtwBarycentre));
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(r.recognize(queries()[i]));
    i = (i + 1) % queries().size();
  }
}

void BM_Features5s(benchmark::State& state) {
  const MmmToFeatures features;
  size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(features(queries()[i]));
    i = (i + 1) % queries().size();
  }
}

void BM_Train550(benchmark::State& state) {
  RecognizerOptions o;
  o.method = static_cast<Method>(state.range(0));
  for (auto _ : state) benchmark::DoNotOptimize(train(trainingSet(), o));
  state.SetLabel(methodName(o.method));
}

}  // namespace

BENCHMARK(BM_Baseline_ExhaustiveDtw550)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Recognize550)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RecognizeBarycentre)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Features5s)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Train550)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK_MAIN();

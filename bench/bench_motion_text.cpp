// Throughput of the seed-format reader (MB/s) against a bare std::from_chars loop over the
// same bytes in the same run: the reader's overhead is the ratio of the two.
#include <benchmark/benchmark.h>

#include <charconv>
#include <random>

#include "mmmsim/core/motion_text.hpp"

namespace {

const std::string& sampleText() {
  static const std::string text = [] {
    mmmsim::Motion m(mmmsim::mmmLayout(), 6000);  // one minute at 100 Hz
    std::mt19937_64 rng(5);
    std::uniform_real_distribution<double> angle(-1.5, 1.5);
    for (int f = 0; f < m.frameCount(); ++f) {
      m.timestamps_ms[f] = f * 10.0;
      for (int i = 0; i < m.dof(); ++i) m.frames(f, i) = angle(rng);
    }
    return mmmsim::formatMotionText(m);
  }();
  return text;
}

void BM_Baseline_FromCharsLoop(benchmark::State& state) {
  const std::string& text = sampleText();
  for (auto _ : state) {
    const char* p = text.data();
    const char* end = p + text.size();
    double sum = 0;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\n')) ++p;
      if (p == end) break;
      double v;
      auto r = std::from_chars(p, end, v);
      sum += v;
      p = r.ptr;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_Baseline_FromCharsLoop)->Unit(benchmark::kMillisecond);

void BM_ParseMotionText(benchmark::State& state) {
  const std::string& text = sampleText();
  for (auto _ : state) {
    mmmsim::Motion m = mmmsim::parseMotionText(text, mmmsim::mmmLayout(), "bench");
    benchmark::DoNotOptimize(m.frames.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseMotionText)->Unit(benchmark::kMillisecond);

void BM_FormatMotionText(benchmark::State& state) {
  const mmmsim::Motion m = mmmsim::parseMotionText(sampleText(), mmmsim::mmmLayout(), "bench");
  for (auto _ : state) {
    std::string s = mmmsim::formatMotionText(m);
    benchmark::DoNotOptimize(s.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(sampleText().size()));
}
BENCHMARK(BM_FormatMotionText)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

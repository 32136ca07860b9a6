// BVH: read throughput (MB/s) of the two shared files against a bare std::from_chars loop over
// the same bytes in the same run (the reader's overhead is the ratio), the BVH forward kinematics
// per frame, the BVH → MMM conversion per frame, and the MMM → BVH writer.
#include <benchmark/benchmark.h>

#include <charconv>
#include <cmath>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_fk.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/converters/bvh_to_mmm.hpp"
#include "mmmsim/converters/mmm_to_bvh.hpp"
#include "mmmsim/core/atomic_file.hpp"

namespace {

const std::string& fileText(int which) {
  static const std::string cmu = mmmsim::readWholeFile(MMMSIM_SHARED_DIR "/data/external/bvh/cmu_131_01.bvh");
  static const std::string threejs = mmmsim::readWholeFile(MMMSIM_SHARED_DIR "/data/external/bvh/threejs_pirouette.bvh");
  return which == 0 ? cmu : threejs;
}

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// Every number of the file through from_chars, skipping words: the least a reader must do.
void BM_Baseline_FromCharsLoop(benchmark::State& state) {
  const std::string& text = fileText(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const char* p = text.data();
    const char* end = p + text.size();
    double sum = 0;
    while (p < end) {
      while (p < end && isSpace(*p)) ++p;
      if (p == end) break;
      double v = 0;
      const auto r = std::from_chars(p, end, v);
      if (r.ec == std::errc()) {
        sum += v;
        p = r.ptr;
      } else {
        while (p < end && !isSpace(*p)) ++p;
      }
    }
    benchmark::DoNotOptimize(sum);
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_Baseline_FromCharsLoop)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ParseBvh(benchmark::State& state) {
  const std::string& text = fileText(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    mmmsim::converters::BvhMotion m = mmmsim::converters::parseBvh(text, "bench");
    benchmark::DoNotOptimize(m.values.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseBvh)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_BvhForwardKinematicsPerFrame(benchmark::State& state) {
  const auto m = mmmsim::converters::parseBvh(fileText(1), "bench");
  mmmsim::converters::BvhPose pose;
  int f = 0;
  for (auto _ : state) {
    mmmsim::converters::bvhForwardKinematics(m.skeleton, m.values.row(f).data(), pose);
    benchmark::DoNotOptimize(pose.p_world_joint.data());
    f = (f + 1) % m.frameCount();
  }
}
BENCHMARK(BM_BvhForwardKinematicsPerFrame);

void BM_BvhToMmm(benchmark::State& state) {
  const auto m = mmmsim::converters::parseBvh(fileText(1), "bench");
  const auto mapping = mmmsim::converters::builtinBvhMapping("threejs");
  for (auto _ : state) {
    auto r = mmmsim::converters::bvhToMmm(m, mapping);
    benchmark::DoNotOptimize(r.motion.frames.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * m.frameCount());  // frames/s
}
BENCHMARK(BM_BvhToMmm)->Unit(benchmark::kMillisecond);

void BM_FormatMmmAsBvh(benchmark::State& state) {
  mmmsim::Motion m(mmmsim::mmmLayout(), 1000);
  for (int f = 0; f < m.frameCount(); ++f) {
    m.timestamps_ms[f] = 10.0 * f;
    for (int i = 0; i < m.dof(); ++i) m.frames(f, i) = 0.3 * std::sin(0.01 * f + i);
  }
  for (auto _ : state) {
    auto t = mmmsim::converters::formatMmmAsBvh(m);
    benchmark::DoNotOptimize(t.text.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * m.frameCount());
}
BENCHMARK(BM_FormatMmmAsBvh)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

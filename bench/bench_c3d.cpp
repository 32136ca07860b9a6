// C3D read throughput (MB/s of file bytes) on cmu_01_01.c3d (1.85 MB, Intel float) and the DEC
// integer c3d.org sample, against baselines over the same bytes in the same run: memcpy of the
// bytes, and reading the file into memory (what readC3d does before decoding).
#include <benchmark/benchmark.h>

#include <cstring>
#include <string>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/core/atomic_file.hpp"

namespace {
const std::string kCmu = MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d";
const std::string kDec = MMMSIM_SHARED_DIR "/data/external/c3d/c3dorg_sample01_Eb015vi.c3d";

const std::string& bytesOf(const std::string& path) {
  static std::string cmu = mmmsim::readWholeFile(kCmu), dec = mmmsim::readWholeFile(kDec);
  return path == kCmu ? cmu : dec;
}

void BM_Baseline_Memcpy(benchmark::State& state) {
  const std::string& bytes = bytesOf(kCmu);
  std::string copy(bytes.size(), '\0');
  for (auto _ : state) {
    std::memcpy(copy.data(), bytes.data(), bytes.size());
    benchmark::DoNotOptimize(copy.data());
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

void BM_Baseline_ReadFile(benchmark::State& state) {
  for (auto _ : state) {
    std::string b = mmmsim::readWholeFile(kCmu);
    benchmark::DoNotOptimize(b.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytesOf(kCmu).size()));
}

void BM_ParseC3d_Cmu(benchmark::State& state) {
  const std::string& bytes = bytesOf(kCmu);
  for (auto _ : state) {
    auto c = mmmsim::c3d::parseC3d(std::string_view(bytes), "cmu");
    benchmark::DoNotOptimize(c.samples.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

void BM_ReadC3d_Cmu(benchmark::State& state) {
  for (auto _ : state) {
    auto c = mmmsim::c3d::readC3d(kCmu);
    benchmark::DoNotOptimize(c.samples.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytesOf(kCmu).size()));
}

void BM_ParseC3d_DecInteger(benchmark::State& state) {
  const std::string& bytes = bytesOf(kDec);
  for (auto _ : state) {
    auto c = mmmsim::c3d::parseC3d(std::string_view(bytes), "dec");
    benchmark::DoNotOptimize(c.samples.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytes.size()));
}

void BM_EncodeC3d_Cmu(benchmark::State& state) {
  const auto capture = mmmsim::c3d::parseC3d(std::string_view(bytesOf(kCmu)), "cmu");
  for (auto _ : state) {
    auto out = mmmsim::c3d::encodeC3d(capture, {mmmsim::c3d::Processor::Intel, mmmsim::c3d::Storage::Float});
    benchmark::DoNotOptimize(out.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations() * bytesOf(kCmu).size()));
}
}  // namespace

BENCHMARK(BM_Baseline_Memcpy)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Baseline_ReadFile)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseC3d_Cmu)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ReadC3d_Cmu)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ParseC3d_DecInteger)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_EncodeC3d_Cmu)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();

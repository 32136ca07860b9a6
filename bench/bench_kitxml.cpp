// KIT MMM XML: read throughput (MB/s) of kitml_00001 against a same-run baseline — tinyxml2
// parsing the same document into a DOM without our number reading — plus our number-parsing
// share, the KIT → MMM mapping and the writer.
#include <benchmark/benchmark.h>
#include <tinyxml2.h>

#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/kit_xml.hpp"
#include "mmmsim/core/atomic_file.hpp"

namespace {

const std::string& kitText() {
  static const std::string text = mmmsim::readWholeFile(MMMSIM_SHARED_DIR "/data/external/mmm/kitml_00001_mmm.xml");
  return text;
}

void BM_Baseline_Tinyxml2Dom(benchmark::State& state) {
  const std::string& text = kitText();
  for (auto _ : state) {
    tinyxml2::XMLDocument doc;
    doc.Parse(text.data(), text.size());
    benchmark::DoNotOptimize(doc.RootElement());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_Baseline_Tinyxml2Dom)->Unit(benchmark::kMillisecond);

void BM_ParseKitXml(benchmark::State& state) {
  const std::string& text = kitText();
  for (auto _ : state) {
    auto m = mmmsim::converters::parseKitXml(text, "bench");
    benchmark::DoNotOptimize(m.joint_position_rad.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(text.size()));
}
BENCHMARK(BM_ParseKitXml)->Unit(benchmark::kMillisecond);

void BM_KitToMmm(benchmark::State& state) {
  const auto kit = mmmsim::converters::parseKitXml(kitText(), "bench");
  for (auto _ : state) {
    auto in = mmmsim::converters::kitToMmm(kit);
    benchmark::DoNotOptimize(in.motion.frames.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * kit.frameCount());
}
BENCHMARK(BM_KitToMmm)->Unit(benchmark::kMicrosecond);

void BM_FormatKitXml(benchmark::State& state) {
  const auto kit = mmmsim::converters::parseKitXml(kitText(), "bench");
  for (auto _ : state) {
    std::string s = mmmsim::converters::formatKitXml(kit);
    benchmark::DoNotOptimize(s.data());
  }
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(kitText().size()));
}
BENCHMARK(BM_FormatKitXml)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

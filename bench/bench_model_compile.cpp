// Compiling the MMM and ARMAR-III models (description → MJCF → mj_loadXML), what every
// `mmmsim check` process pays once; baseline in the same run: writing the MJCF text alone.
#include <benchmark/benchmark.h>

#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

namespace {

using namespace mmmsim;

void BM_WriteMjcfArmar3(benchmark::State& state) {
  const models::ModelDescription d = models::buildArmar3();
  for (auto _ : state) benchmark::DoNotOptimize(models::writeMjcf(d));
}
void BM_CompileArmar3(benchmark::State& state) {
  const models::ModelDescription d = models::buildArmar3();
  for (auto _ : state) benchmark::DoNotOptimize(sim::Model::fromDescription(d));
}
void BM_CompileMmm(benchmark::State& state) {
  const models::ModelDescription d = models::buildMmm();
  for (auto _ : state) benchmark::DoNotOptimize(sim::Model::fromDescription(d));
}
BENCHMARK(BM_WriteMjcfArmar3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompileArmar3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CompileMmm)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

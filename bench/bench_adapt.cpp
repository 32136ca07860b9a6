// adapt of a 10-minute 100 Hz human motion against `check` of the same trajectory (the issue's
// goal: adapt ≤ 10× the check's time on one core). The motion: the real KIT capture kitml_00001
// played forwards and backwards until it lasts ten minutes (60,000 frames; every frame is in
// collision with the platform as f2 gives it, so every frame is retargeted). Baseline, same run:
// the full check (every frame and between frames) of adapt's output.
#include <benchmark/benchmark.h>

#include <ctime>

#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/validate/adapt/adapt.hpp"

namespace {

using namespace mmmsim;

Motion tenMinutes() {
  const Motion kit = converters::readKitAsMmm(MMMSIM_SHARED_DIR "/data/external/mmm/kitml_00001_mmm.xml").motion;
  const int frames = 60000, n = kit.frameCount();
  Motion m(kit.layout, frames);
  for (int k = 0; k < frames; ++k) {
    const int cycle = k / (n - 1), phase = k % (n - 1);
    m.frames.row(k) = kit.frames.row(cycle % 2 == 0 ? phase : n - 1 - phase);  // ping-pong: no jump at the seams
    m.timestamps_ms[static_cast<size_t>(k)] = k * 10.0;
  }
  return m;
}

struct Fixture {
  std::shared_ptr<const validate::Robot> robot = validate::armar3Robot();
  Motion mmm = tenMinutes();
  adapt::AdaptOptions options;
  adapt::AdaptResult result = adapt::adaptMotion(mmm, robot, options);
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

void BM_Adapt_TenMinutes(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    const adapt::AdaptResult r = adapt::adaptMotion(f.mmm, f.robot, f.options);
    benchmark::DoNotOptimize(r.pass);
    state.counters["pass"] = r.pass;
    state.counters["rounds"] = static_cast<double>(r.rounds.size());
    state.counters["stretch"] = r.retime.stretch;
    state.counters["s_retarget"] = r.seconds_retarget;
    state.counters["s_timing"] = r.seconds_timing;
    state.counters["s_check"] = r.seconds_check;
  }
  state.SetItemsProcessed(state.iterations() * f.mmm.frameCount());
}
BENCHMARK(BM_Adapt_TenMinutes)->Unit(benchmark::kSecond)->Iterations(1);

void BM_Check_AdaptedOutput(benchmark::State& state) {
  const Fixture& f = fixture();
  for (auto _ : state) {
    const validate::RobotCheck c = validate::checkOnRobot(f.robot, f.result.output, f.options.check);
    benchmark::DoNotOptimize(c.result.pass);
    state.counters["frames"] = c.result.frames;
  }
  state.SetItemsProcessed(state.iterations() * f.result.output.frameCount());
}
BENCHMARK(BM_Check_AdaptedOutput)->Unit(benchmark::kSecond)->Iterations(2);

}  // namespace

BENCHMARK_MAIN();

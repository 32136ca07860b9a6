// Marker fitting speed on cmu_01_01.c3d (frames per second, one core) against a same-run
// baseline: one mj_kinematics + mj_comPos + mj_jacSite per marker per frame (the cost of one
// Jacobian evaluation, i.e. a lower bound for one solver iteration).
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

namespace {
const mmmsim::c3d::Capture& capture() {
  static const mmmsim::c3d::Capture c = mmmsim::c3d::readC3d(MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d");
  return c;
}

void BM_BaselineJacobianPass(benchmark::State& state) {
  mmmsim::models::MmmParams p;
  p.allowed_collisions = false;
  const auto model = mmmsim::sim::Model::fromDescription(mmmsim::models::buildMmm(p));
  mmmsim::sim::Data data(model);
  const auto set = mmmsim::markerfit::loadMarkerSet("cmu");
  std::vector<int> sites;
  for (const auto& m : set.markers) sites.push_back(model.requireSite(m.site));
  std::vector<double> jac(static_cast<size_t>(3 * model.nv()));
  for (auto _ : state) {
    mj_kinematics(model.get(), data.get());
    mj_comPos(model.get(), data.get());
    for (int s : sites) mj_jacSite(model.get(), data.get(), jac.data(), nullptr, s);
    benchmark::DoNotOptimize(jac.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_BaselineJacobianPass);

/// Whole fit (no calibration) of the first 240 frames; items = frames.
void BM_FitFrames(benchmark::State& state) {
  mmmsim::markerfit::FitOptions opt;
  opt.calibrate = state.range(0) != 0;
  opt.first_frame = capture().first_frame;
  opt.last_frame = capture().first_frame + 239;
  opt.calibration_frames = 20;
  const auto set = mmmsim::markerfit::loadMarkerSet("cmu");
  for (auto _ : state) {
    const auto r = mmmsim::markerfit::fitCapture(capture(), set, opt);
    benchmark::DoNotOptimize(r.rms_mm.median);
  }
  state.SetItemsProcessed(state.iterations() * 240);
}
BENCHMARK(BM_FitFrames)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);
}  // namespace

BENCHMARK_MAIN();

// Marker fitting speed on cmu_01_01.c3d (frames per second, one core) for each per-frame solver,
// against a same-run baseline: one mj_kinematics + mj_comPos + mj_jacSite per marker (one
// Jacobian evaluation of one frame, i.e. a lower bound for one solver iteration).
// BM_FitFrames/<solver>/<calibrate>: fitCapture on C3D frames 40..1239 (1200 frames, 10 s),
// warm-started frame to frame; items = frames, over the whole call (model set-up, calibration
// when on, final pass). Counters: final_pass_fps = frames / CPU time of the final pass (the
// per-frame fitting rate, per core), calibration_cpu_s, setup_s (wall), iter_per_frame and
// the accuracy (median / p95 of the per-frame marker RMS). calibrate = 0 fits the nominal
// marker sites (RMS ≈ 60 mm), so its rate is that of a harder problem than the real use.
#include <benchmark/benchmark.h>

#include <mujoco/mujoco.h>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

namespace {
namespace mf = mmmsim::markerfit;

const mmmsim::c3d::Capture& capture() {
  static const mmmsim::c3d::Capture c = mmmsim::c3d::readC3d(MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d");
  return c;
}

void BM_BaselineJacobianPass(benchmark::State& state) {
  mmmsim::models::MmmParams p;
  p.allowed_collisions = false;
  const auto model = mmmsim::sim::Model::fromDescription(mmmsim::models::buildMmm(p));
  mmmsim::sim::Data data(model);
  const auto set = mf::loadMarkerSet("cmu");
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

/// The per-capture setup fitCapture does before any frame: the MMM description at H = 2 m and
/// its compilation into a MuJoCo model.
void BM_ModelSetup(benchmark::State& state) {
  mmmsim::models::MmmParams p;
  p.height_m = 2.0;
  p.allowed_collisions = false;
  for (auto _ : state) {
    const auto model = mmmsim::sim::Model::fromDescription(mmmsim::models::buildMmm(p));
    benchmark::DoNotOptimize(model.get());
  }
}
BENCHMARK(BM_ModelSetup)->Unit(benchmark::kMillisecond);

/// Args: solver (0 lm, 1 ceres), calibrate (0/1).
void BM_FitFrames(benchmark::State& state) {
  mf::FitOptions opt;
  opt.solver = state.range(0) == 0 ? mf::Solver::Lm : mf::Solver::Ceres;
  opt.calibrate = state.range(1) != 0;
  opt.height_m = 1.8;  // what the height search picks for this file; skips estimate and search
  opt.first_frame = 40;
  opt.last_frame = 1239;
  const auto set = mf::loadMarkerSet("cmu");
  mf::FitResult r;
  for (auto _ : state) {
    r = mf::fitCapture(capture(), set, opt);
    // (Not DoNotOptimize(r.rms_mm.median): with this GCC and Google Benchmark its "+m,r" operand
    // can hand back a clobbered double.)
    benchmark::DoNotOptimize(r.frames.data());
  }
  long iterations = 0;
  for (const auto& f : r.frames) iterations += f.iterations;
  state.counters["median_rms_mm"] = r.rms_mm.median;
  state.counters["p95_rms_mm"] = r.rms_mm.p95;
  state.counters["iter_per_frame"] = static_cast<double>(iterations) / static_cast<double>(r.frames.size());
  state.counters["setup_s"] = r.setup_seconds;
  state.counters["calibration_cpu_s"] = r.calibration_cpu_seconds;
  state.counters["final_pass_fps"] = static_cast<double>(r.frames.size()) / r.fit_cpu_seconds;
  state.SetItemsProcessed(state.iterations() * static_cast<long>(r.frames.size()));
}
BENCHMARK(BM_FitFrames)
    ->ArgNames({"ceres", "calibrate"})
    ->Args({0, 0})
    ->Args({1, 0})
    ->Args({0, 1})
    ->Args({1, 1})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
}  // namespace

BENCHMARK_MAIN();

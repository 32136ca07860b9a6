// Generic retargeting MMM → Unitree G1 (converters/robot_retarget, G1's scene.xml) and the checker
// on its result, against the checker alone on the same trajectory, in the same run (issue 21:
// goal ≥ 1000 retargeted frames/s per core).
//
// Motions: kitml_00001 (378 frames, 3.8 s) and a long one: kitml_00001 played forwards and
// backwards to 60 s (6,000 frames; the joins have no jumps).
// BM_Retarget: RobotRetarget::retarget only (per run: every frame; the MMM kinematics, stance
//   detection and the frame loop).
// BM_RetargetAndCheck: retarget, then checkOnRobot (every check G1 gets, ground checks included).
// BM_CheckOnly: checkOnRobot on the retargeted trajectory (computed once, outside the timing).
// Counters: frames/s (items_per_second, CPU time).
#include <benchmark/benchmark.h>

#include <memory>

#include "g1_fixtures.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/validate/check_on_robot.hpp"

namespace {

using namespace mmmsim;

struct Input {
  Motion mmm;
  double height_m = 1.75;
};

Input kitml() {
  const auto path = std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml";
  const converters::MotionRead r = converters::readMotionAnyDetailed(path, converters::MotionFormat::Kit);
  return {r.motion, r.height_m.value_or(1.75)};
}

/// kitml_00001 forwards, backwards, forwards … up to `frames` frames at its own rate.
Input pingPong(const Input& in, int frames) {
  Input out{Motion(in.mmm.layout, frames), in.height_m};
  const int n = in.mmm.frameCount();
  const double dt = in.mmm.timestamps_ms[1] - in.mmm.timestamps_ms[0];
  for (int k = 0; k < frames; ++k) {
    const int period = k / (n - 1), offset = k % (n - 1);
    out.mmm.frames.row(k) = in.mmm.frames.row(period % 2 == 0 ? offset : n - 1 - offset);
    out.mmm.timestamps_ms[static_cast<size_t>(k)] = k * dt;
  }
  return out;
}

const Input& motion(int which) {
  static const Input short_motion = kitml();
  static const Input long_motion = pingPong(short_motion, 6000);
  return which == 0 ? short_motion : long_motion;
}

const converters::RobotRetarget& retargeter(double height_m) {
  static const auto robot = test::g1Robot();
  static const converters::RobotRetarget rt(robot->model, robot->layout, *robot->definition, height_m,
                                            converters::retargetOptions(*robot->definition));
  return rt;
}

void label(benchmark::State& state) { state.SetLabel(state.range(0) == 0 ? "kitml_00001 (378 frames)" : "60 s ping-pong (6000 frames)"); }

void BM_Retarget(benchmark::State& state) {
  const Input& in = motion(static_cast<int>(state.range(0)));
  const auto& rt = retargeter(in.height_m);
  for (auto _ : state) benchmark::DoNotOptimize(rt.retarget(in.mmm));
  state.SetItemsProcessed(state.iterations() * in.mmm.frameCount());
  label(state);
}

void BM_RetargetAndCheck(benchmark::State& state) {
  const Input& in = motion(static_cast<int>(state.range(0)));
  const auto& rt = retargeter(in.height_m);
  for (auto _ : state) {
    const Motion out = rt.retarget(in.mmm);
    benchmark::DoNotOptimize(validate::checkOnRobot(test::g1Robot(), out).result.pass);
  }
  state.SetItemsProcessed(state.iterations() * in.mmm.frameCount());
  label(state);
}

void BM_CheckOnly(benchmark::State& state) {
  const Input& in = motion(static_cast<int>(state.range(0)));
  const Motion out = retargeter(in.height_m).retarget(in.mmm);
  for (auto _ : state) benchmark::DoNotOptimize(validate::checkOnRobot(test::g1Robot(), out).result.pass);
  state.SetItemsProcessed(state.iterations() * in.mmm.frameCount());
  label(state);
}

BENCHMARK(BM_Retarget)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_RetargetAndCheck)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_CheckOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

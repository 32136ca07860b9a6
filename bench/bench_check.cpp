// The pre-flight checker on ARMAR-III against a bare mj_kinematics + mj_collision loop over the
// same states, in the same run (issue 4: goal ≤ 1.5× the bare loop; a 10-minute 100 Hz
// trajectory, 60 000 frames, checked in < 2 s on one core).
//
// BM_Bare_KinematicsCollision: for every frame, copy the joint values into qpos, mj_kinematics,
//   mj_collision, nothing else (the model as compiled, one mjData).
// BM_Check_AllChecks: check() with all eight checks (defaults: margin, jump, clearance 0,
//   sub-stepping at 0.02 rad, velocity/acceleration from the profile), building the report data.
// BM_Check_SelfCollisionOnly: just SelfCollisionCheck (the part that costs).
// Counters: states/s (items_per_second, CPU time), checked_states, and for BM_Check_* the ratio of
// its CPU time per run to the bare loop's over the same frames, measured in the same process
// ("x_bare"; > 1 = slower than the bare loop).
#include <benchmark/benchmark.h>

#include <ctime>
#include <memory>
#include <random>

#include "mmmsim/validate/robot.hpp"
#include "mmmsim/validate/run_checks.hpp"
#include "mmmsim/validate/self_collision_check.hpp"
#include "mmmsim/validate/trajectory_generator.hpp"

namespace {

using namespace mmmsim;
using namespace mmmsim::validate;

struct Fixture {
  std::shared_ptr<const Robot> robot = armar3Robot();
  Trajectory trajectory;
  Limits limits;
  CheckOptions options;

  Fixture() {
    const Trajectory bound = bindTrajectory(robot->model, Motion(robot->layout, 1));
    limits = robotLimits(*robot, bound);
    // Ten minutes at 100 Hz: one long seeded clean trajectory (many minimum-jerk segments).
    GeneratorOptions g;
    g.segments = 500;
    TrajectoryGenerator generator(*robot, limits, g);
    std::mt19937_64 rng(42);
    Motion m = generator.clean(rng);
    const int frames = 60000;
    Motion ten(robot->layout, frames);
    for (int k = 0; k < frames; ++k) {
      ten.frames.row(k) = m.frames.row(std::min(k, m.frameCount() - 1));
      ten.timestamps_ms[k] = k * 10.0;
    }
    if (m.frameCount() < frames) throw std::runtime_error("bench: generated motion too short");
    trajectory = bindTrajectory(robot->model, ten);
  }
};

const Fixture& fixture() {
  static const Fixture f;
  return f;
}

/// The bare loop; returns contacts seen (so nothing is optimised away).
long long bareLoop(const mjModel* m, mjData* d, const Trajectory& t) {
  long long contacts = 0;
  for (int k = 0; k < t.frameCount(); ++k) {
    for (int j = 0; j < t.jointCount(); ++j) d->qpos[t.joints[j].qpos_adr] = t.q(k, j);
    mj_kinematics(m, d);
    mj_collision(m, d);
    contacts += d->ncon;
  }
  return contacts;
}

double bareSecondsPerState() {
  static const double seconds = [] {
    const Fixture& f = fixture();
    sim::Data data(f.robot->model);
    const mjModel* m = f.robot->model.get();
    mjData* d = data.get();
    double best = 1e30;
    for (int rep = 0; rep < 3; ++rep) {  // CPU time, like Google Benchmark's rates (the machine is shared)
      const std::clock_t c0 = std::clock();
      benchmark::DoNotOptimize(bareLoop(m, d, f.trajectory));
      best = std::min(best, static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC);
    }
    return best / f.trajectory.frameCount();
  }();
  return seconds;
}

void BM_Bare_KinematicsCollision(benchmark::State& state) {
  const Fixture& f = fixture();
  sim::Data data(f.robot->model);
  const mjModel* m = f.robot->model.get();
  mjData* d = data.get();
  for (auto _ : state) benchmark::DoNotOptimize(bareLoop(m, d, f.trajectory));
  state.SetItemsProcessed(state.iterations() * f.trajectory.frameCount());
  state.counters["frames"] = f.trajectory.frameCount();
}
BENCHMARK(BM_Bare_KinematicsCollision)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void runCheck(benchmark::State& state, bool all) {
  const Fixture& f = fixture();
  const CheckInput in{f.robot->model.get(), &f.trajectory, &f.limits, &f.options};
  std::vector<std::unique_ptr<Check>> checks;
  if (all) checks = defaultChecks();
  else checks.push_back(std::make_unique<SelfCollisionCheck>());
  long long states = 0;
  bool pass = false;
  for (auto _ : state) {
    const CheckResult r = check(in, checks);
    states = r.checked_states;
    pass = r.pass;
    benchmark::DoNotOptimize(r);
  }
  state.SetItemsProcessed(state.iterations() * states);
  state.counters["checked_states"] = static_cast<double>(states);
  state.counters["pass"] = pass;
  state.counters["bare_us_per_state"] = bareSecondsPerState() * 1e6;
  // The checker's time per run over the bare loop's time for the same frames.
  state.counters["x_bare"] = benchmark::Counter(bareSecondsPerState() * f.trajectory.frameCount(),
                                                benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

void BM_Check_AllChecks(benchmark::State& state) { runCheck(state, true); }
BENCHMARK(BM_Check_AllChecks)->Unit(benchmark::kMillisecond)->MinTime(2.0);

void BM_Check_SelfCollisionOnly(benchmark::State& state) { runCheck(state, false); }
BENCHMARK(BM_Check_SelfCollisionOnly)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();

// Pure-Eigen forward kinematics of a description against MuJoCo's mj_kinematics (the baseline,
// same model, same configurations, same run), and the cost of the allowed-collision list.
#include <benchmark/benchmark.h>

#include <random>

#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;

namespace {

const models::ModelDescription& mmm() {
  static const models::ModelDescription d = [] {
    models::MmmParams p;
    p.allowed_collisions = false;
    return models::buildMmm(p);
  }();
  return d;
}

std::vector<Eigen::VectorXd> configurations(const models::ModelDescription& d, int n) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < n; ++i) {
    Eigen::VectorXd q(d.dof());
    for (int k = 0; k < d.dof(); ++k) q[k] = u(rng);
    qs.push_back(q);
  }
  return qs;
}

void BM_Baseline_MjKinematics_Mmm(benchmark::State& state) {
  const sim::Model m = sim::Model::fromDescription(mmm());
  sim::Data data(m);
  const auto qs = configurations(mmm(), 256);
  size_t i = 0;
  for (auto _ : state) {
    mju_copy(data->qpos, qs[i++ % qs.size()].data(), m.nq());
    mj_kinematics(m.get(), data.get());
    benchmark::DoNotOptimize(data->xpos[3]);
  }
}
BENCHMARK(BM_Baseline_MjKinematics_Mmm);

void BM_EigenForwardKinematics_Mmm(benchmark::State& state) {
  const auto qs = configurations(mmm(), 256);
  std::vector<models::Pose> poses;
  size_t i = 0;
  for (auto _ : state) {
    models::forwardKinematics(mmm(), qs[i++ % qs.size()], poses);
    benchmark::DoNotOptimize(poses[1].p_m);
  }
}
BENCHMARK(BM_EigenForwardKinematics_Mmm);

void BM_AllowedCollisions_Armar3_2000Samples(benchmark::State& state) {
  models::Armar3Params p;
  p.allowed_collisions = false;
  const models::ModelDescription d = models::buildArmar3(p);
  for (auto _ : state) benchmark::DoNotOptimize(models::computeAllowedCollisions(d).excluded.size());
}
BENCHMARK(BM_AllowedCollisions_Armar3_2000Samples)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

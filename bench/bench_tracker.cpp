// The markerless tracker's speed on 640 × 480 stereo pairs: BM_Track tracks one pair per
// iteration (image processing + annealed particle filter) at the particle count of the accuracy
// table (600 particles × 3 layers, IK proposals on), with 1 and 2 threads. Same-run baselines:
// BM_GradientMapsOfPair (the two gradient maps every frame needs, i.e. the fixed per-frame image
// cost) and BM_DecodePngPair (reading one pair of PNG files from memory, what `mmmsim track`
// pays on top).
//
// Input: 30 synthetic frames (tracker/synthetic_view: the hmc primitives drawn flat over a plain
// background, skin-coloured head and hands, noise σ = 3) of a person 2.5 m in front of an
// ARMAR-III-like rig (f = 533 px, baseline 0.093 m), both arms and the trunk swinging in a loop of
// 30 frames (hands below the head on the first frame, as the initialisation assumes) so that the
// tracker keeps tracking (no re-initialisation) while the benchmark cycles through them.
// The first-frame search runs outside the timed loop.
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <opencv2/imgcodecs.hpp>
#include <vector>

#include "mmmsim/core/body_height.hpp"
#include "mmmsim/tracker/synthetic_view.hpp"
#include "mmmsim/tracker/tracker.hpp"

namespace {

using namespace mmmsim::tracker;

constexpr int kLoopFrames = 30;
constexpr double kHeight_m = mmmsim::kDefaultBodyHeight_m;

struct Input {
  StereoRig rig;
  std::vector<cv::Mat> left, right;
  std::vector<std::vector<std::uint8_t>> png_left, png_right;
};

const Input& input() {
  static const Input in = [] {
    Input s;
    Eigen::Matrix3d R_world_cam;
    R_world_cam.col(0) = Eigen::Vector3d(1, 0, 0);
    R_world_cam.col(1) = Eigen::Vector3d(0, 0, -1);
    R_world_cam.col(2) = Eigen::Vector3d(0, 1, 0);
    R_world_cam = Eigen::AngleAxisd(-0.15, Eigen::Vector3d::UnitX()).toRotationMatrix() * R_world_cam;
    s.rig = makeIdealRig(640, 480, 533.0, 0.093, R_world_cam, Eigen::Vector3d(0, 0, 1.5));
    const HmcGeometry g = HmcGeometry::fromHeight(kHeight_m);
    SyntheticAppearance look;
    for (int f = 0; f < kLoopFrames; ++f) {
      const double phase = 2 * std::numbers::pi * f / kLoopFrames;
      HmcState q = HmcState::Zero();
      q[kTx] = 0.1 * std::sin(phase);
      q[kTy] = 2.5;
      q[kTz] = 0.53 * kHeight_m;
      q[kBTz] = std::numbers::pi + 0.2 * std::sin(phase);
      q[kLSx] = 0.3;
      q[kLSy] = 1.2 + 0.5 * std::sin(phase);
      q[kLEx] = 1.0 + 0.4 * std::sin(2 * phase);
      q[kRSx] = 0.8 + 0.4 * std::sin(phase);
      q[kRSz] = 0.2;
      q[kRSy] = -0.3;
      q[kREx] = 0.8 + 0.3 * std::cos(phase);
      HmcPose pose;
      forwardKinematics(g, q, pose);
      look.noise_seed = 2 * f + 1;
      s.left.push_back(drawSyntheticView(g, pose, s.rig.camera[0], look));
      look.noise_seed = 2 * f + 2;
      s.right.push_back(drawSyntheticView(g, pose, s.rig.camera[1], look));
      s.png_left.emplace_back();
      s.png_right.emplace_back();
      cv::imencode(".png", s.left.back(), s.png_left.back());
      cv::imencode(".png", s.right.back(), s.png_right.back());
    }
    return s;
  }();
  return in;
}

void BM_Track(benchmark::State& state) {
  const Input& in = input();
  TrackerOptions o;
  o.particles = static_cast<int>(state.range(0));
  o.threads = static_cast<int>(state.range(1));
  o.height_m = kHeight_m;
  Tracker tracker(in.rig, o);
  tracker.track(in.left[0], in.right[0]);  // first-frame search, not timed
  int f = 1;
  double hand_cue_error_m = 0;
  for (auto _ : state) {
    const FrameResult r = tracker.track(in.left[static_cast<size_t>(f)], in.right[static_cast<size_t>(f)]);
    benchmark::DoNotOptimize(r.q.data());
    if (r.measurement.valid[kRightHand])
      hand_cue_error_m = std::max(hand_cue_error_m, (r.pose.p_world_hand_cue_m[1] - r.measurement.p_world_m[kRightHand]).norm());
    f = (f + 1) % kLoopFrames;
  }
  state.counters["frames_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  // A sanity value: the tracker kept the waving hand (its cue point near the measurement).
  state.counters["max_hand_cue_gap_mm"] = 1000 * hand_cue_error_m;
}
BENCHMARK(BM_Track)->Args({600, 1})->Args({600, 2})->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_GradientMapsOfPair(benchmark::State& state) {
  const Input& in = input();
  GradientOptions o;
  GradientMap maps[2];
  int f = 0;
  for (auto _ : state) {
    maps[0].compute(in.left[static_cast<size_t>(f)], o);
    maps[1].compute(in.right[static_cast<size_t>(f)], o);
    benchmark::DoNotOptimize(maps[0].image().data);
    f = (f + 1) % kLoopFrames;
  }
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_GradientMapsOfPair)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_DecodePngPair(benchmark::State& state) {
  const Input& in = input();
  int f = 0;
  for (auto _ : state) {
    const cv::Mat l = cv::imdecode(in.png_left[static_cast<size_t>(f)], cv::IMREAD_COLOR);
    const cv::Mat r = cv::imdecode(in.png_right[static_cast<size_t>(f)], cv::IMREAD_COLOR);
    benchmark::DoNotOptimize(l.data);
    benchmark::DoNotOptimize(r.data);
    f = (f + 1) % kLoopFrames;
  }
  state.counters["pairs_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_DecodePngPair)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

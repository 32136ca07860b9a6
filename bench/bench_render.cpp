// Stereo rendering throughput on this machine's GL (Mesa llvmpipe: software) for the wave_2m
// scenario scene (MMM + ARMAR-III, floor, backdrop), 640×480, against same-run baselines:
//  - UpdateSceneOnly: pose + mjv_updateScene for both cameras, no GL (the CPU floor);
//  - Pair1x1: the same two renders into a 1×1 viewport (GL call overhead without pixel fill).
// items_per_second = stereo pairs per second. The GL back end is Auto (GLFW with DISPLAY, else
// EGL surfaceless); scripts/bench.sh pins one core, so llvmpipe rasterises on one thread there.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <memory>

#include "mmmsim/render/gl_context.hpp"
#include "mmmsim/render/image_noise.hpp"
#include "mmmsim/render/async_png_writer.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/render/stereo_scenario.hpp"
#include "mmmsim/render/stereo_scene.hpp"

namespace {

using namespace mmmsim;
using namespace mmmsim::render;

struct Setup {
  std::unique_ptr<GlContext> gl = GlContext::create();
  StereoScenario scenario = loadStereoScenario(std::filesystem::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo/wave_2m.json");
  Motion motion = worldMotion(scenario);
  StereoScene scene = buildStereoScene(scenario);
  sim::Data data{scene.model};
};

Setup& setup() {
  static Setup s;
  return s;
}

RenderSettings settingsFor(const StereoScenario& s, int w, int h) {
  RenderSettings r;
  r.width = w;
  r.height = h;
  r.geom_groups = kSceneGroups;
  r.shadows = s.scene.shadows;
  return r;
}

void renderPairs(benchmark::State& state, int w, int h, RenderRequest request, int slices = 0, int stacks = 0) {
  Setup& s = setup();
  RenderSettings settings = settingsFor(s.scenario, w, h);
  settings.numslices = slices;
  settings.numstacks = stacks;
  OffscreenRenderer renderer(s.scene.model.get(), settings);
  RenderedImages images;
  int f = 0;
  for (auto _ : state) {
    s.scene.setPose(s.data.get(), s.motion.frames.row(f).data());
    renderer.render(s.data.get(), s.scene.left_camera, request, images);
    renderer.render(s.data.get(), s.scene.right_camera, request, images);
    benchmark::DoNotOptimize(images.bgr.data);
    f = (f + 1) % s.motion.frameCount();
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_StereoPair_640x480_RGB(benchmark::State& state) { renderPairs(state, 640, 480, {true, false, false}); }
void BM_StereoPair_640x480_RGB_Depth_Seg(benchmark::State& state) { renderPairs(state, 640, 480, {true, true, true}); }
void BM_Baseline_Pair1x1(benchmark::State& state) { renderPairs(state, 1, 1, {true, false, false}); }
// MuJoCo's default tessellation (28 × 16) instead of the scene's 48 × 24.
void BM_StereoPair_640x480_RGB_Coarse(benchmark::State& state) { renderPairs(state, 640, 480, {true, false, false}, 28, 16); }

void BM_Baseline_UpdateSceneOnly(benchmark::State& state) {
  Setup& s = setup();
  OffscreenRenderer renderer(s.scene.model.get(), settingsFor(s.scenario, 640, 480));
  int f = 0;
  mjvCamera camera;
  mjv_defaultCamera(&camera);
  camera.type = mjCAMERA_FIXED;
  for (auto _ : state) {
    s.scene.setPose(s.data.get(), s.motion.frames.row(f).data());
    for (int cam : {s.scene.left_camera, s.scene.right_camera}) {
      camera.fixedcamid = cam;
      mjv_updateScene(renderer.model(), s.data.get(), &renderer.options(), nullptr, &camera, mjCAT_ALL, &renderer.scene());
    }
    benchmark::DoNotOptimize(renderer.scene().ngeom);
    f = (f + 1) % s.motion.frameCount();
  }
  state.SetItemsProcessed(state.iterations());
}

// What `mmmsim render` adds per pair besides rendering: noise on both images and PNG encoding
// (done on a background thread by the sequence writer; measured here synchronously).
void BM_PairNoiseAndPng(benchmark::State& state) {
  Setup& s = setup();
  OffscreenRenderer renderer(s.scene.model.get(), settingsFor(s.scenario, 640, 480));
  RenderedImages images;
  s.scene.setPose(s.data.get(), s.motion.frames.row(0).data());
  renderer.render(s.data.get(), s.scene.left_camera, {true, false, false}, images);
  cv::Mat image, scratch;
  std::vector<unsigned char> png;
  std::uint64_t stream = 0;
  for (auto _ : state) {
    for (int c = 0; c < 2; ++c) {
      images.bgr.copyTo(image);
      addGaussianNoise(image, 2.0, 1, stream++, scratch);
      encodePng(image, png);
    }
    benchmark::DoNotOptimize(png.data());
  }
  state.SetItemsProcessed(state.iterations());
}

// Wall-clock time: llvmpipe rasterises on its own threads, so CPU time of this thread says little.
BENCHMARK(BM_Baseline_UpdateSceneOnly)->Unit(benchmark::kMicrosecond)->UseRealTime();
BENCHMARK(BM_Baseline_Pair1x1)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();
BENCHMARK(BM_StereoPair_640x480_RGB)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_StereoPair_640x480_RGB_Coarse)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_StereoPair_640x480_RGB_Depth_Seg)->Unit(benchmark::kMillisecond)->MinTime(3.0)->UseRealTime();
BENCHMARK(BM_PairNoiseAndPng)->Unit(benchmark::kMillisecond)->MinTime(2.0)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();

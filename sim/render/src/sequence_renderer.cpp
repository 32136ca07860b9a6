// `mmmsim render`: scenario → stereo sequence directory (see sequence_renderer.hpp).
#include "mmmsim/render/sequence_renderer.hpp"

#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>

#include "mmmsim/render/async_png_writer.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/render/ground_truth.hpp"
#include "mmmsim/render/image_noise.hpp"
#include "mmmsim/render/offscreen_renderer.hpp"
#include "mmmsim/render/stereo_scene.hpp"

namespace mmmsim::render {
namespace {

namespace fs = std::filesystem;

/// z-depth (m) → 16-bit millimetres, 0 = no surface, saturating at 65.535 m.
void depthToMillimetres(const cv::Mat& depth_m, cv::Mat& out) { depth_m.convertTo(out, CV_16U, 1000.0); }

/// geom id (−1 = none) → 16-bit id + 1.
void geomIdsToLabels(const cv::Mat& geom_id, cv::Mat& out) { geom_id.convertTo(out, CV_16U, 1.0, 1.0); }

std::string sequenceJson(const StereoScenario& s, const StereoScene& scene, const SequenceOptions& o, int frames,
                         bool hmc) {
  nlohmann::ordered_json j;
  j["scenario"] = s.name;
  j["description"] = s.description;
  j["frames"] = frames;
  j["rate_hz"] = s.rate_hz;
  j["seed"] = o.seed;
  j["image_width"] = s.cameras.width;
  j["image_height"] = s.cameras.height;
  j["subject_height_m"] = s.subject.height_m;
  j["noise_sigma"] = s.scene.noise_sigma;
  j["left"] = "left/%06d.png";
  j["right"] = "right/%06d.png";
  if (o.depth) j["depth"] = {{"left", "depth/left_%06d.png"}, {"right", "depth/right_%06d.png"}, {"units", "mm, 0 = no surface"}};
  if (o.segmentation) {
    j["segmentation"] = {{"left", "segmentation/left_%06d.png"}, {"right", "segmentation/right_%06d.png"},
                         {"values", "mjModel geom id + 1, 0 = background"}};
    const mjModel* m = scene.model.get();
    nlohmann::ordered_json geoms = nlohmann::ordered_json::array();
    for (int g = 0; g < m->ngeom; ++g) {
      const char* gname = mj_id2name(m, mjOBJ_GEOM, g);
      const char* bname = mj_id2name(m, mjOBJ_BODY, m->geom_bodyid[g]);
      geoms.push_back({{"label", g + 1}, {"geom", gname ? gname : ""}, {"body", bname ? bname : ""},
                       {"human", scene.isHumanBody(m->geom_bodyid[g])}});
    }
    j["segmentation"]["labels"] = geoms;
  }
  j["calibration"] = "calibration.yml";
  j["groundtruth"] = {{"mmm", "groundtruth/mmm.txt"}, {"points", "groundtruth/points.csv"}};
  if (hmc) j["groundtruth"]["hmc"] = "groundtruth/hmc.txt";
  nlohmann::ordered_json points = nlohmann::ordered_json::array();
  for (int p = 0; p < kGtPointCount; ++p) points.push_back(gtPointName(p));
  j["points"] = points;
  j["frames_of_reference"] =
      "world: x = subject's right at zero heading / robot's right, y = forward, z = up; left camera: OpenCV (x right, y "
      "down, z forward); pixels: OpenCV (centre of the top-left pixel is (0, 0))";
  j["head_point"] = "head centre as in the HMC model (score_Head): 0.065 H above the skull base joint, 0.01 H forward";
  j["hand_point"] = "MMM hand centre (score_LHand / score_RHand, half the hand length below the wrist)";
  return j.dump(2) + "\n";
}

}  // namespace

SequenceSummary renderSequence(const StereoScenario& s, const SequenceOptions& o) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path& out = o.out_dir;
  if (out.empty()) throw UsageError("no output directory");
  for (const char* name : {"calibration.yml", "sequence.json", "scene.xml"})
    ensureNotAnInput(out / name, {s.source});
  fs::create_directories(out / "left");
  fs::create_directories(out / "right");
  fs::create_directories(out / "groundtruth");
  if (o.depth) fs::create_directories(out / "depth");
  if (o.segmentation) fs::create_directories(out / "segmentation");

  StereoScenario scenario = s;
  if (o.frames > 0) scenario.frames = o.frames;
  const Motion motion = worldMotion(scenario);
  const int frames = motion.frameCount();

  const StereoScene scene = buildStereoScene(scenario);
  sim::Data data(scene.model);
  mjData* d = data.get();

  auto gl = GlContext::create(o.backend);
  RenderSettings settings;
  settings.width = scenario.cameras.width;
  settings.height = scenario.cameras.height;
  settings.shadows = scenario.scene.shadows;
  settings.geom_groups = kSceneGroups;
  OffscreenRenderer renderer(scene.model.get(), settings);
  const RenderRequest request{true, o.depth, o.segmentation};

  // The calibration is fixed for the sequence: the cameras do not move with the human.
  scene.setPose(d, motion.frames.row(0).data());
  StereoCalibration calibration{pinholeFromMujoco(scene.model.get(), d, scene.left_camera, settings.width, settings.height),
                                pinholeFromMujoco(scene.model.get(), d, scene.right_camera, settings.width, settings.height)};
  writeCalibrationYaml(out / "calibration.yml", calibration);
  writeFileAtomically(out / "scene.xml", scene.mjcf);

  writeMotionText(out / "groundtruth" / "mmm.txt", motion);
  bool hmc_written = false;
  if (o.to_hmc) {
    writeMotionText(out / "groundtruth" / "hmc.txt", o.to_hmc(motion));
    hmc_written = true;
  }

  std::string csv = groundTruthCsvHeader();
  RenderedImages images;
  cv::Mat noise_scratch, u16;
  AsyncPngWriter png;
  ProgressBar progress("render " + scenario.name, frames, frames >= 10 ? o.progress : ProgressBar::Mode::Never);
  const int cameras[2] = {scene.left_camera, scene.right_camera};
  const char* sides[2] = {"left", "right"};
  for (int f = 0; f < frames; ++f) {
    scene.setPose(d, motion.frames.row(f).data());
    for (int c = 0; c < 2; ++c) {
      renderer.render(d, cameras[c], request, images);
      const std::string index = fmt::format("{:06d}", f);
      if (o.depth) {
        depthToMillimetres(images.depth_m, u16);
        png.write(out / "depth" / (std::string(sides[c]) + "_" + index + ".png"), u16);
      }
      if (o.segmentation) {
        geomIdsToLabels(images.geom_id, u16);
        png.write(out / "segmentation" / (std::string(sides[c]) + "_" + index + ".png"), u16);
      }
      addGaussianNoise(images.bgr, scenario.scene.noise_sigma, o.seed, 2 * static_cast<std::uint64_t>(f) + c, noise_scratch);
      png.write(out / sides[c] / (index + ".png"), images.bgr);
    }
    csv += groundTruthCsvRows(f, motion.timestamps_ms[static_cast<size_t>(f)], computeGroundTruth(scene, calibration, d));
    progress.update(f + 1);
  }
  png.flush();
  writeFileAtomically(out / "groundtruth" / "points.csv", csv);
  writeFileAtomically(out / "sequence.json", sequenceJson(scenario, scene, o, frames, hmc_written));
  progress.finish();
  SequenceSummary summary;
  summary.frames = frames;
  summary.hmc_written = hmc_written;
  summary.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

}  // namespace mmmsim::render

// mmmsim track DIR [--particles N] [--layers L] [--no-ik] [--no-recovery] --out hmc.txt [--mmm mmm.txt]
//                  [--eval report.json] [--diagnostics frames.csv] [--picture frame.png] [--seed S] [--threads T] [--height H] [--init-from-gt]
// The markerless stereo tracker on a rendered (or any calibrated) stereo sequence directory.
#include <fmt/format.h>

#include <algorithm>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "command.hpp"
#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/tracker/diagnostics.hpp"
#include "mmmsim/tracker/evaluation.hpp"
#include "mmmsim/tracker/overlay.hpp"
#include "mmmsim/tracker/sequence.hpp"

namespace mmmsim::cli {
namespace {

// --picture: the chosen frame (default: the largest hand error with ground truth, else the last).
void writeTrackPicture(const std::string& path, int frame, const tracker::TrackRun& run, const tracker::StereoSequence& seq) {
  const int frames = static_cast<int>(run.poses.size());
  if (frame >= frames) throw UsageError(fmt::format("--picture-frame {}: the run has {} frames", frame, frames));
  std::string why = "chosen";
  if (frame < 0) {
    frame = frames - 1;
    why = "last frame";
    if (seq.truth) {
      const std::vector<double>& hands_mm = tracker::evaluateRun(run.poses, *seq.truth).group("hands").per_frame_mm;
      frame = static_cast<int>(std::max_element(hands_mm.begin(), hands_mm.end()) - hands_mm.begin());
      why = fmt::format("largest hand error {:.0f} mm", hands_mm[static_cast<size_t>(frame)]);
    }
  }
  const auto f = static_cast<size_t>(frame);
  const cv::Mat image = tracker::drawTrackedFrame(tracker::readSequenceImage(seq.left[f]), seq.rig.camera[0], run.poses[f],
                                                  seq.truth ? &(*seq.truth)[f] : nullptr,
                                                  fmt::format("{}  frame {} ({}){}", seq.dir.filename().string(), frame, why,
                                                              run.frames[f].recovered ? ", recovered here" : ""));
  std::vector<unsigned char> png;
  cv::imencode(".png", image, png);
  writeFileAtomically(path, std::string(png.begin(), png.end()));
}

}  // namespace

void registerTrack(CLI::App& app) {
  struct Options {
    std::string dir, out, mmm, eval, diagnostics, picture;
    int particles = 0, layers = 0, threads = 2, frames = 0, picture_frame = -1;
    std::uint64_t seed = 1;
    double height_m = 0;
    bool no_ik = false, init_from_gt = false, quiet = false, no_recovery = false;
    double recovery_gap_m = tracker::RecoveryOptions{}.head_gap_m;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("track", "Track the 14-DoF hmc model in a calibrated stereo sequence (SPEC §8)");
  sub->add_option("DIR", opt->dir, "sequence directory (calibration.yml, left/, right/; as written by mmmsim render)")
      ->required()
      ->check(CLI::ExistingDirectory);
  sub->add_option("--out", opt->out, "HMC trajectory (seed text format, mm / rad)")->required();
  sub->add_option("--mmm", opt->mmm, "also write its MMM conversion through f1");
  sub->add_option("--eval", opt->eval, "JSON report of the 3D errors against groundtruth/points.csv and the speed");
  sub->add_option("--diagnostics", opt->diagnostics,
                  "CSV per frame and hand: what was measured, estimate − truth in the left camera frame, measured − true skin centroid "
                  "(needs ground truth)");
  sub->add_option("--particles", opt->particles, "particle count (default: the tracker's)")->check(CLI::PositiveNumber);
  sub->add_option("--layers", opt->layers, "annealing layers per frame (default: the tracker's)")->check(CLI::PositiveNumber);
  sub->add_flag("--no-ik", opt->no_ik, "no inverse-kinematics proposals from the measured hands");
  sub->add_option("--picture", opt->picture,
                  "PNG of one frame: the left image with the estimate (green) and the ground truth (red) projected");
  sub->add_option("--picture-frame", opt->picture_frame, "frame of --picture (default: the largest hand error, else the last)")
      ->check(CLI::NonNegativeNumber);
  sub->add_flag("--no-recovery", opt->no_recovery, "never re-initialise when the estimate has lost the head");
  sub->add_option("--recovery-gap", opt->recovery_gap_m, "head gap (m) that counts as lost (prior-free head blob to the model's head)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  sub->add_option("--seed", opt->seed, "random seed (same seed → same output)");
  sub->add_option("--threads", opt->threads, "threads for the particle evaluation")->check(CLI::PositiveNumber);
  sub->add_option("--height", opt->height_m, "subject height in m (default: estimated on the first frame)")
      ->check(CLI::Range(1.0, 2.5));
  sub->add_option("--frames", opt->frames, "track only the first N frames")->check(CLI::PositiveNumber);
  sub->add_flag("--init-from-gt", opt->init_from_gt, "debugging only: start from the ground truth instead of the first-frame search");
  sub->add_flag("--quiet", opt->quiet, "no summary on stderr");
  addCommand(app, sub, [opt] {
    const tracker::StereoSequence seq = tracker::openStereoSequence(opt->dir);
    std::vector<std::filesystem::path> inputs{seq.dir / "calibration.yml"};
    for (const auto& p : seq.left) inputs.push_back(p);
    for (const auto& p : seq.right) inputs.push_back(p);
    for (const std::string& out : {opt->out, opt->mmm, opt->eval, opt->diagnostics, opt->picture})
      if (!out.empty()) ensureNotAnInput(out, inputs);
    if ((!opt->eval.empty() || !opt->diagnostics.empty()) && !seq.truth)
      throw UsageError(std::string(opt->eval.empty() ? "--diagnostics" : "--eval") +
                       " needs ground truth: " + (seq.dir / "groundtruth" / "points.csv").string() + " is missing");

    tracker::RunOptions run_options;
    tracker::TrackerOptions& t = run_options.tracker;
    if (opt->particles > 0) t.particles = opt->particles;
    if (opt->layers > 0) t.layers = opt->layers;
    t.ik_sampling = !opt->no_ik;
    t.recovery.enabled = !opt->no_recovery;
    t.recovery.head_gap_m = opt->recovery_gap_m;
    t.seed = opt->seed;
    t.threads = opt->threads;
    if (opt->height_m > 0) t.height_m = opt->height_m;
    run_options.init_from_ground_truth = opt->init_from_gt;
    run_options.max_frames = opt->frames;
    const tracker::TrackRun run = tracker::trackSequence(seq, run_options);

    writeMotionText(opt->out, run.hmc);
    if (!opt->mmm.empty()) writeMotionText(opt->mmm, converters::hmcToMmm(run.hmc));
    if (!opt->quiet)
      std::cerr << fmt::format("mmmsim track: {} frames, {} particles × {} layers, {:.1f} frames/s (tracking), {:.1f} frames/s with PNG "
                               "decoding, height {:.3f} m, {} recoveries\n",
                               run.frames.size(), t.particles, t.layers, run.fps(),
                               run.frames.size() / std::max(1e-9, run.track_seconds + run.io_seconds), run.geometry.height_m,
                               std::count_if(run.frames.begin(), run.frames.end(), [](const tracker::FrameResult& r) { return r.recovered; }));
    if (seq.truth) {
      const tracker::Evaluation ev = tracker::evaluateRun(run.poses, *seq.truth);
      if (!opt->quiet) {
        std::cerr << fmt::format("  {:<10} {:>9} {:>9} {:>9} {:>10}\n", "error (mm)", "mean", "median", "max", "> 100 mm");
        for (const tracker::ErrorStats& g : ev.groups)
          std::cerr << fmt::format("  {:<10} {:>9.1f} {:>9.1f} {:>9.1f} {:>9.1f}%\n", g.name, g.mean_mm, g.median_mm, g.max_mm,
                                   100.0 * g.share_over_100mm);
      }
      if (!opt->eval.empty()) writeFileAtomically(opt->eval, tracker::evaluationJson(ev, run, seq, run_options).dump(2) + "\n");
      if (!opt->diagnostics.empty()) writeFileAtomically(opt->diagnostics, tracker::diagnosticsCsv(run, seq));
    }
    if (!opt->picture.empty()) writeTrackPicture(opt->picture, opt->picture_frame, run, seq);
    return 0;
  });
}

}  // namespace mmmsim::cli

#include "mmmsim/tracker/evaluation.hpp"
#include "mmmsim/tracker/overlay.hpp"

#include <algorithm>
#include <chrono>

#include "mmmsim/core/error.hpp"
#include "mmmsim/tracker/hmc_from_models.hpp"

namespace mmmsim::tracker {

namespace {


// The model point that corresponds to a ground-truth point.
// `samples`: every point error of the group; s.per_frame_mm: the larger error per frame.
void summarise(ErrorStats& s, std::vector<double> samples) {
  if (samples.empty()) return;
  double sum = 0;
  for (double x : samples) sum += x;
  s.mean_mm = sum / static_cast<double>(samples.size());
  s.max_mm = *std::max_element(samples.begin(), samples.end());
  std::sort(samples.begin(), samples.end());
  const size_t n = samples.size();
  s.median_mm = n % 2 ? samples[n / 2] : 0.5 * (samples[n / 2 - 1] + samples[n / 2]);
  int over = 0;
  for (double x : s.per_frame_mm) over += x > 100.0;
  s.share_over_100mm = s.per_frame_mm.empty() ? 0.0 : static_cast<double>(over) / static_cast<double>(s.per_frame_mm.size());
}

}  // namespace

TrackRun trackSequence(const StereoSequence& seq, const RunOptions& o) {
  TrackRun run;
  const int frames = o.max_frames > 0 ? std::min(o.max_frames, seq.frameCount()) : seq.frameCount();
  Tracker tracker(seq.rig, o.tracker, o.geometry ? o.geometry : GeometryFactory(hmcGeometryFromModels));
  if (o.init_from_ground_truth) {
    if (!seq.truth_hmc || !seq.subject_height_m)
      throw UsageError("--init-from-gt needs groundtruth/hmc.txt and subject_height_m in sequence.json");
    Eigen::Matrix<double, kHmcDof, 1> v = seq.truth_hmc->frames.row(0).transpose();
    HmcState q = fromHmcFileVector(v);
    q.head<3>() += o.init_offset_m;
    tracker.initialiseFrom(q, *seq.subject_height_m);
  }
  run.hmc = Motion(hmcLayout(), frames);
  using Clock = std::chrono::steady_clock;
  for (int i = 0; i < frames; ++i) {
    const auto t0 = Clock::now();
    const cv::Mat left = readSequenceImage(seq.left[static_cast<size_t>(i)]);
    const cv::Mat right = readSequenceImage(seq.right[static_cast<size_t>(i)]);
    const auto t1 = Clock::now();
    FrameResult r = tracker.track(left, right);
    const auto t2 = Clock::now();
    run.io_seconds += std::chrono::duration<double>(t1 - t0).count();
    run.track_seconds += std::chrono::duration<double>(t2 - t1).count();
    run.hmc.frames.row(i) = toHmcFileVector(r.q).transpose();
    run.hmc.timestamps_ms[static_cast<size_t>(i)] = seq.timestamps_ms[static_cast<size_t>(i)];
    run.poses.push_back(r.pose);
    run.frames.push_back(std::move(r));
    if (o.progress) o.progress(i + 1, frames);
  }
  run.geometry = tracker.geometry();
  return run;
}

const ErrorStats& Evaluation::group(const std::string& name) const {
  for (const ErrorStats& g : groups)
    if (g.name == name) return g;
  throw std::out_of_range("no error group " + name);
}

Evaluation evaluateRun(const std::vector<HmcPose>& est, const std::vector<TruthFrame>& truth) {
  struct Group {
    const char* name;
    std::vector<int> points;
  };
  const std::vector<Group> groups = {
      {"head", {static_cast<int>(TruthPoint::Head)}},
      {"shoulders", {static_cast<int>(TruthPoint::LeftShoulder), static_cast<int>(TruthPoint::RightShoulder)}},
      {"elbows", {static_cast<int>(TruthPoint::LeftElbow), static_cast<int>(TruthPoint::RightElbow)}},
      {"wrists", {static_cast<int>(TruthPoint::LeftWrist), static_cast<int>(TruthPoint::RightWrist)}},
      {"hands", {static_cast<int>(TruthPoint::LeftHand), static_cast<int>(TruthPoint::RightHand)}},
  };
  Evaluation e;
  e.frames = static_cast<int>(std::min(est.size(), truth.size()));
  for (const Group& g : groups) {
    ErrorStats s;
    s.name = g.name;
    std::vector<double> samples;
    for (int f = 0; f < e.frames; ++f) {
      double worst = 0;
      for (int p : g.points) {
        const double err = 1000.0 * (estimatePoint(est[static_cast<size_t>(f)], static_cast<TruthPoint>(p)) - truth[static_cast<size_t>(f)][static_cast<size_t>(p)]).norm();
        worst = std::max(worst, err);
        samples.push_back(err);
      }
      s.per_frame_mm.push_back(worst);
    }
    summarise(s, std::move(samples));
    e.groups.push_back(std::move(s));
  }
  return e;
}

nlohmann::ordered_json evaluationJson(const Evaluation& ev, const TrackRun& run, const StereoSequence& seq, const RunOptions& o) {
  nlohmann::ordered_json j;
  j["sequence"] = seq.dir.string();
  j["frames"] = ev.frames;
  j["particles"] = o.tracker.particles;
  j["layers"] = o.tracker.layers;
  j["ik_sampling"] = o.tracker.ik_sampling;
  j["seed"] = o.tracker.seed;
  j["threads"] = o.tracker.threads;
  j["init_from_ground_truth"] = o.init_from_ground_truth;
  j["subject_height_used_m"] = run.geometry.height_m;
  j["image_width"] = seq.rig.camera[0].width;
  j["image_height"] = seq.rig.camera[0].height;
  j["fps"] = run.fps();
  j["fps_including_png_decoding"] = (run.track_seconds + run.io_seconds) > 0 ? run.frames.size() / (run.track_seconds + run.io_seconds) : 0.0;
  j["error_definition"] =
      "3D distance (mm, world frame) between the tracker's model point and the ground-truth point; mean/median/max over "
      "every point of the group (both sides pooled) and frame; share_over_100mm = share of frames in which any point of "
      "the group is farther than 100 mm; per_frame: the larger error of the group's points";
  nlohmann::ordered_json groups = nlohmann::ordered_json::object();
  for (const ErrorStats& g : ev.groups) {
    groups[g.name] = {{"mean_mm", g.mean_mm},
                      {"median_mm", g.median_mm},
                      {"max_mm", g.max_mm},
                      {"share_over_100mm", g.share_over_100mm}};
  }
  j["errors"] = groups;
  nlohmann::ordered_json per_frame = nlohmann::ordered_json::array();
  for (int f = 0; f < ev.frames; ++f) {
    nlohmann::ordered_json row;
    row["frame"] = f;
    for (const ErrorStats& g : ev.groups) row[g.name + "_mm"] = g.per_frame_mm[static_cast<size_t>(f)];
    const FrameResult& r = run.frames[static_cast<size_t>(f)];
    row["measured"] = {r.measurement.valid[kHead], r.measurement.valid[kLeftHand], r.measurement.valid[kRightHand]};
    per_frame.push_back(row);
  }
  j["per_frame"] = per_frame;
  nlohmann::ordered_json recoveries = nlohmann::ordered_json::array();
  for (int f = 0; f < static_cast<int>(run.frames.size()); ++f)
    if (run.frames[static_cast<size_t>(f)].recovered) recoveries.push_back(f);
  j["recoveries"] = recoveries;  // frames where the tracker found itself lost and searched again
  return j;
}

}  // namespace mmmsim::tracker

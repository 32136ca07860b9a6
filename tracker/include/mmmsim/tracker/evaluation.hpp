#pragma once
// Tracking a whole sequence and scoring it against the ground truth: per-frame 3D errors (mm) of
// head, shoulders, elbows, wrists and hands, summarised as mean, median, max and the share of
// frames above 100 mm, plus frames per second.
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/tracker/sequence.hpp"
#include "mmmsim/tracker/tracker.hpp"

namespace mmmsim::tracker {

struct TrackRun {
  Motion hmc;                        ///< hmcLayout(), mm and rad, the sequence's timestamps
  std::vector<HmcPose> poses;        ///< forward kinematics of each estimate (world, m)
  std::vector<FrameResult> frames;   ///< per-frame details
  double track_seconds = 0;          ///< image processing + filter (wall clock), images already decoded
  double io_seconds = 0;             ///< PNG decoding
  HmcGeometry geometry;              ///< the tracker's model after the first frame (height used, sleeves)
  double fps() const { return track_seconds > 0 ? static_cast<double>(frames.size()) / track_seconds : 0; }
};

struct RunOptions {
  TrackerOptions tracker;
  bool init_from_ground_truth = false;  ///< debugging only: start from groundtruth/hmc.txt
  /// With init_from_ground_truth: the start moved by this much (world, m) — a deliberately wrong
  /// state, for testing loss detection and recovery.
  Eigen::Vector3d init_offset_m = Eigen::Vector3d::Zero();
  int max_frames = 0;                   ///< ≤ 0: all
  GeometryFactory geometry;             ///< empty: hmcGeometryFromModels
  std::function<void(int frame, int frames)> progress;
};

/// Tracks the sequence from its first frame. Throws InputError for unreadable images, UsageError
/// when init_from_ground_truth is asked for without ground truth.
TrackRun trackSequence(const StereoSequence& sequence, const RunOptions& options);

/// Error statistics of one group of points (both sides pooled for shoulders, elbows, …).
struct ErrorStats {
  std::string name;
  std::vector<double> per_frame_mm;   ///< per frame: the larger error of the group's points
  /// Over every point of the group and every frame (both sides pooled).
  double mean_mm = 0, median_mm = 0, max_mm = 0;
  double share_over_100mm = 0;        ///< share of frames in which any point of the group exceeds 100 mm
};

struct Evaluation {
  std::vector<ErrorStats> groups;     ///< head, shoulders, elbows, wrists, hands
  int frames = 0;
  const ErrorStats& group(const std::string& name) const;
};

/// Errors of the estimates against the truth (same frame count; first `frames` frames otherwise).
Evaluation evaluateRun(const std::vector<HmcPose>& estimates, const std::vector<TruthFrame>& truth);

/// The report: sequence, settings, fps, per-group statistics and per-frame errors.
nlohmann::ordered_json evaluationJson(const Evaluation& evaluation, const TrackRun& run, const StereoSequence& sequence,
                                      const RunOptions& options);

}  // namespace mmmsim::tracker

#pragma once
// Fitting the MMM model to C3D marker trajectories (SPEC §5, markers → MMM): per frame, weighted
// nonlinear least squares over the 52 MMM DoF within the MMM joint limits (Ceres, analytic
// Jacobians from MuJoCo's mj_jacSite), warm-started from the previous frame; the first frame is
// initialised by a rigid (Kabsch) fit of the pelvis/torso markers. Missing markers drop their
// residuals. Optionally (default on) a one-time per-capture calibration moves every model marker
// site in its body frame to where the subject's marker sits (see README.md).
#include <Eigen/Core>
#include <functional>
#include <string>
#include <vector>

#include "mmmsim/converters/c3d/capture.hpp"
#include "mmmsim/converters/markerfit/marker_set.hpp"
#include "mmmsim/core/motion.hpp"

namespace mmmsim::markerfit {

/// Per-frame solver: the hand-written bounded Levenberg–Marquardt (default; README gives the
/// measured reason) or Ceres' Levenberg–Marquardt with the same residuals, bounds and Jacobians.
enum class Solver { Lm, Ceres };
/// "lm" / "ceres".
const char* solverName(Solver solver);
/// Parses "lm" / "ceres"; throws UsageError otherwise.
Solver parseSolver(const std::string& name);

struct FitOptions {
  Solver solver = Solver::Lm;  ///< per-frame solver
  double height_m = 0.0;  ///< body height H [m]; 0 = estimate from the markers
  long first_frame = -1;  ///< C3D frame number of the first frame to fit; -1 = the file's first
  long last_frame = -1;   ///< C3D frame number of the last frame (inclusive); -1 = the file's last
  bool calibrate = true;  ///< per-capture marker-offset calibration before the final pass
  /// When the height is estimated (height_m = 0) and calibrate is on: try H = estimate × {0.85,
  /// 0.9, 0.95, 1, 1.05} with a short calibration each and keep the best (README).
  bool search_height = true;
  int calibration_frames = 60;   ///< frames (spread over the range) used by the calibration
  int calibration_rounds = 4;    ///< alternations of pose fit and offset update
  double max_offset_mm = 120.0;  ///< a calibrated site moves at most this far from the nominal
  int max_iterations = 25;       ///< solver iterations per frame (warm start)
  /// Start each frame of the final pass from the previous frame plus the previous frame-to-frame
  /// change (constant velocity) instead of the previous frame itself.
  bool extrapolate = true;
  int first_frame_iterations = 200;  ///< iterations for the first frame (rigid initialisation)
  /// Scale of the prior residual λ·(q − q_previous frame) per DoF, in metres of marker residual per
  /// radian (rotations) and per metre (root translation): it resolves DoF the markers do not determine
  /// (e.g. sternoclavicular vs shoulder) without noticeably moving the marker fit.
  double prior_weight = 0.004;
  /// Called after each fitted frame of the final pass with (frames done, frames total).
  std::function<void(long, long)> progress;
};

/// One marker's error in one frame.
struct MarkerError {
  std::string label;
  double error_mm = 0.0;
};

/// The fit of one frame.
struct FrameFit {
  long frame_number = 0;   ///< C3D frame number
  double time_ms = 0.0;    ///< timestamp of the fitted motion frame
  int visible = 0;         ///< mapped markers seen in this frame (the others dropped)
  double rms_mm = 0.0;     ///< RMS of the visible markers' distances model site ↔ marker
  double max_mm = 0.0;     ///< largest of those distances
  std::vector<MarkerError> worst;  ///< the three largest, descending
  int iterations = 0;      ///< solver iterations
  bool converged = false;  ///< the solver reported convergence (not the iteration limit)
};

/// Per-marker summary of the whole fit.
struct MarkerSummary {
  std::string label;
  std::string site;
  Eigen::Vector3d calibration_offset_mm = Eigen::Vector3d::Zero();  ///< site moved by (body frame)
  double mean_error_mm = 0.0;  ///< over the frames where the marker was seen
  int seen_frames = 0;
};

/// Distribution of one per-frame number.
struct Stats {
  double mean = 0, median = 0, p95 = 0, max = 0;
};

struct FitResult {
  Motion motion;  ///< MMM layout (seed order), tRT in mm, angles in rad, timestamps in ms
  std::vector<FrameFit> frames;
  std::vector<MarkerSummary> markers;        ///< the mapped markers found in the file
  std::vector<std::string> unmapped_labels;  ///< marker-set labels absent from the file
  double height_m = 0.0;
  bool height_estimated = false;
  double height_estimate_m = 0.0;  ///< the marker-distance estimate (= height_m unless searched)
  bool height_searched = false;    ///< height_m is the best of the height search
  bool calibrated = false;
  Solver solver = Solver::Lm;
  Stats rms_mm, max_mm;
  double fit_seconds = 0.0;  ///< wall time of the final pass (excluding calibration)
  double fit_cpu_seconds = 0.0;          ///< CPU time of the final pass (this thread)
  double calibration_cpu_seconds = 0.0;  ///< CPU time of the calibration (this thread)
  double calibration_seconds = 0.0;  ///< wall time of the calibration
  double setup_seconds = 0.0;  ///< wall time of the height estimate and search, model build and solver set-up
};

/// Fits the capture. Throws InputError when the capture has no frames, lacks the set's required
/// labels (fewer than 3 of its init markers, or fewer than half of its markers or 6; the message
/// lists the missing labels), or a marker-set site does not exist in the MMM model (message names
/// the set and marker); UsageError for a frame range outside the file.
FitResult fitCapture(const c3d::Capture& capture, const MarkerSet& set, const FitOptions& options = {});

/// Body height [m] from the markers: for every pair of mapped markers carried by the same rigid
/// model body, the median measured distance over the frames divided by the model distance at
/// H = 1 m; the median of those ratios. Returns 0 when fewer than 3 pairs are usable.
double estimateHeight(const c3d::Capture& capture, const MarkerSet& set);

/// The JSON report (schema in converters/markerfit/README.md).
std::string fitReportJson(const FitResult& result, const std::string& c3d_file, const std::string& marker_set);

/// Statistics of values (mean, median, p95 by nearest rank, max); all zero when empty.
Stats statsOf(std::vector<double> values);

}  // namespace mmmsim::markerfit

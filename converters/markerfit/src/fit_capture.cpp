// fitCapture: height, model, per-capture marker calibration, then the sequential per-frame fit.
#include <algorithm>
#include <array>
#include <chrono>
#include <ctime>
#include <cmath>
#include <limits>
#include <memory>

#include <fmt/format.h>

#include "capture_markers.hpp"
#include "frame_solver.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/qpos_map.hpp"
#include "rigid_init.hpp"

namespace mmmsim::markerfit {
namespace {

using detail::FrameSolver;
using detail::MappedMarkers;
using Clock = std::chrono::steady_clock;

double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }

/// CPU time of the calling thread [s] (robust against other processes on a shared machine).
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Root joint qpos addresses: translation x, y, z and the X'Z'Y' hinges.
struct RootAddresses {
  int tx, ty, tz, rx, rz, ry;
  int body;  ///< the body the root joints move (pelvis)
};

RootAddresses rootAddresses(const sim::Model& model) {
  auto adr = [&](const char* name) { return model->jnt_qposadr[model.requireJoint(name)]; };
  return {adr("RTtx_joint"), adr("RTty_joint"), adr("RTtz_joint"), adr("RTx_joint"), adr("RTz_joint"), adr("RTy_joint"),
          model->jnt_bodyid[model.requireJoint("RTx_joint")]};
}

/// Per-marker distances [m] at q (visible markers only; others 0).
void markerErrors(FrameSolver& solver, const Eigen::VectorXd& q, const Eigen::Matrix3Xd& targets, const std::vector<char>& visible,
                  Eigen::VectorXd& err_m) {
  solver.kinematics(q);
  err_m.setZero(solver.markerCount());
  for (int k = 0; k < solver.markerCount(); ++k)
    if (visible[static_cast<size_t>(k)]) err_m[k] = (solver.sitePosition(k) - targets.col(k)).norm();
}

double rmsOf(const Eigen::VectorXd& err_m, const std::vector<char>& visible) {
  double s = 0;
  int n = 0;
  for (int k = 0; k < err_m.size(); ++k)
    if (visible[static_cast<size_t>(k)]) s += err_m[k] * err_m[k], ++n;
  return n ? std::sqrt(s / n) : 0.0;
}

/// Sets the root of q (keeping the other joints) by a Kabsch fit of the init markers (all
/// visible markers when fewer than 3 init markers are seen). Returns false when < 3 are seen.
bool rigidInit(FrameSolver& solver, const MappedMarkers& mapped, const RootAddresses& root, const Eigen::Matrix3Xd& targets,
               const std::vector<char>& visible, Eigen::VectorXd& q, bool root_body_only = false) {
  Eigen::VectorXd q_local = q;
  for (int a : {root.tx, root.ty, root.tz, root.rx, root.rz, root.ry}) q_local[a] = 0.0;
  solver.kinematics(q_local);
  std::vector<int> use;
  for (int k = 0; k < solver.markerCount(); ++k)
    if (visible[static_cast<size_t>(k)] && mapped.markers[static_cast<size_t>(k)].init &&
        (!root_body_only || solver.siteBodyId(k) == root.body))
      use.push_back(k);
  if (root_body_only && use.size() < 3) return false;
  if (use.size() < 3) {
    use.clear();
    for (int k = 0; k < solver.markerCount(); ++k)
      if (visible[static_cast<size_t>(k)]) use.push_back(k);
  }
  if (use.size() < 3) return false;
  Eigen::Matrix3Xd p_model(3, static_cast<long>(use.size())), p_meas(3, static_cast<long>(use.size()));
  for (size_t i = 0; i < use.size(); ++i) {
    p_model.col(static_cast<long>(i)) = solver.sitePosition(use[i]);
    p_meas.col(static_cast<long>(i)) = targets.col(use[i]);
  }
  const detail::RigidTransform T = detail::kabsch(p_model, p_meas);
  const Eigen::Vector3d angles = decomposeEuler(kXZY, T.R).solution[0];
  q = q_local;
  q[root.rx] = angles[0];
  q[root.rz] = angles[1];
  q[root.ry] = angles[2];
  q[root.tx] = T.t[0];
  q[root.ty] = T.t[1];
  q[root.tz] = T.t[2];
  return true;
}

/// A frame without a usable previous pose (the first one): several starts, the one with the
/// lowest marker RMS after `iterations` kept. Starts: the rigid fit of all init markers and of
/// the pelvis ones only, each with the other joints of every pose in `joint_starts`, and
/// `known_pose` (e.g. from the calibration) as it is. False when no start could be made.
bool fitWithoutHistory(FrameSolver& solver, const MappedMarkers& mapped, const RootAddresses& root, const Eigen::Matrix3Xd& targets,
                       const std::vector<char>& visible, const std::vector<Eigen::VectorXd>& joint_starts,
                       const Eigen::VectorXd* known_pose, int iterations, Eigen::VectorXd& q, FrameSolver::Result& result) {
  Eigen::VectorXd q_try, err;
  double best = std::numeric_limits<double>::infinity();
  auto attempt = [&](Eigen::VectorXd start) {
    const FrameSolver::Result r = solver.solve(targets, visible, start, start, iterations);
    markerErrors(solver, start, targets, visible, err);
    const double rms = rmsOf(err, visible);
    if (rms < best) best = rms, q = start, result = r;
  };
  for (const Eigen::VectorXd& joints : joint_starts) {
    for (bool pelvis_only : {false, true}) {
      q_try = joints;
      if (rigidInit(solver, mapped, root, targets, visible, q_try, pelvis_only)) attempt(q_try);
    }
  }
  if (known_pose) attempt(*known_pose);
  return std::isfinite(best);
}

/// The markers a fit needs: at least 3 of the set's init (pelvis/torso) markers for the rigid
/// start and at least half of the set (and 6) overall, else the file does not carry this set.
void checkRequiredLabels(const c3d::Capture& capture, const MarkerSet& set, const MappedMarkers& mapped) {
  int init_total = 0, init_found = 0;
  for (const MarkerMapping& m : set.markers) init_total += m.init;
  for (const MarkerMapping& m : mapped.markers) init_found += m.init;
  std::string missing_init, missing;
  for (const std::string& label : mapped.unmapped) {
    missing += (missing.empty() ? "" : ", ") + label;
    for (const MarkerMapping& m : set.markers)
      if (m.label == label && m.init) missing_init += (missing_init.empty() ? "" : ", ") + label;
  }
  const size_t found = mapped.markers.size();
  if (init_found < std::min(3, init_total))
    throw InputError(capture.source, 0, 0,
                     fmt::format("POINT:LABELS: marker set '{}' needs at least 3 of its pelvis/torso markers; missing: {}", set.name,
                                 missing_init));
  if (found < 6 || 2 * found < set.markers.size())
    throw InputError(capture.source, 0, 0,
                     fmt::format("POINT:LABELS: only {} of the {} markers of marker set '{}' are in the file; missing: {}", found,
                                 set.markers.size(), set.name, missing));
}

/// Per-capture calibration: alternately fit the poses of the calibration frames and move each
/// marker site (in its body frame) by the component-wise median of its residual.
/// Returns the pose of the first coarse frame (frame index, qpos) after the last refit, or
/// index -1 when the calibration found no frame to work with.
std::pair<long, Eigen::VectorXd> calibrate(FrameSolver& solver, const c3d::Capture& capture, const MappedMarkers& mapped,
                                           const RootAddresses& root, long i0, long i1, const FitOptions& opt,
                                           std::vector<Eigen::Vector3d>& offset_m, double* mean_rms_m = nullptr) {
  const int n = solver.markerCount();
  const long frames = i1 - i0 + 1;
  const int K = std::max(1, opt.calibration_frames);
  const long step = std::max<long>(1, frames / (4L * K));
  Eigen::Matrix3Xd targets;
  std::vector<char> visible;
  // Coarse sequential pass (warm start across `step` frames) to get poses of every candidate.
  struct Cal {
    long index;
    Eigen::VectorXd q;
  };
  std::vector<Cal> coarse;
  Eigen::VectorXd q = Eigen::VectorXd::Zero(solver.nq());
  bool started = false;
  for (long f = i0; f <= i1; f += step) {
    const int seen = detail::framePositions(capture, mapped, f, targets, visible);
    if (!started) {
      FrameSolver::Result r;
      if (!fitWithoutHistory(solver, mapped, root, targets, visible, {Eigen::VectorXd::Zero(solver.nq())}, nullptr,
                             opt.first_frame_iterations, q, r))
        continue;
      started = true;
    } else {
      solver.solve(targets, visible, q, q, 2 * opt.max_iterations);
    }
    if (seen >= std::max(6, (n * 4) / 5)) coarse.push_back({f, q});
  }
  if (coarse.empty()) {
    if (mean_rms_m) *mean_rms_m = std::numeric_limits<double>::infinity();
    return {-1, q};
  }
  std::vector<Cal> cal;
  const size_t stride = std::max<size_t>(1, coarse.size() / static_cast<size_t>(K));
  for (size_t i = 0; i < coarse.size(); i += stride) cal.push_back(coarse[i]);
  const double max_offset = opt.max_offset_mm * 1e-3;
  std::vector<std::vector<double>> comp(3);
  for (int round = 0; round < opt.calibration_rounds; ++round) {
    // Offset update from the current poses.
    for (int k = 0; k < n; ++k) {
      for (auto& c : comp) c.clear();
      for (const Cal& c : cal) {
        detail::framePositions(capture, mapped, c.index, targets, visible);
        if (!visible[static_cast<size_t>(k)]) continue;
        solver.kinematics(c.q);
        const Eigen::Vector3d e_body = solver.siteBodyRotation(k).transpose() * (targets.col(k) - solver.sitePosition(k));
        for (int a = 0; a < 3; ++a) comp[static_cast<size_t>(a)].push_back(e_body[a]);
      }
      if (comp[0].size() < 3) continue;
      Eigen::Vector3d delta;
      for (int a = 0; a < 3; ++a) {
        auto& v = comp[static_cast<size_t>(a)];
        std::nth_element(v.begin(), v.begin() + static_cast<long>(v.size() / 2), v.end());
        delta[a] = v[v.size() / 2];
      }
      Eigen::Vector3d total = offset_m[static_cast<size_t>(k)] + delta;
      if (total.norm() > max_offset) total *= max_offset / total.norm();
      solver.moveSite(k, total - offset_m[static_cast<size_t>(k)]);
      offset_m[static_cast<size_t>(k)] = total;
    }
    // Pose refit with the moved sites.
    for (Cal& c : cal) {
      detail::framePositions(capture, mapped, c.index, targets, visible);
      solver.solve(targets, visible, c.q, c.q, 2 * opt.max_iterations);
    }
  }
  if (mean_rms_m) {
    Eigen::VectorXd err;
    double sum = 0.0;
    for (const Cal& c : cal) {
      detail::framePositions(capture, mapped, c.index, targets, visible);
      markerErrors(solver, c.q, targets, visible, err);
      sum += rmsOf(err, visible);
    }
    *mean_rms_m = sum / static_cast<double>(cal.size());
  }
  return {cal.front().index, cal.front().q};
}

/// The MMM at height H compiled, with the frame solver for the mapped markers.
struct Fitter {
  sim::Model model;
  std::unique_ptr<FrameSolver> solver;
  RootAddresses root;
};

Fitter makeFitter(double height_m, const MarkerSet& set, const MappedMarkers& mapped, const FitOptions& opt) {
  models::MmmParams params;
  params.height_m = height_m;
  params.allowed_collisions = false;
  Fitter fitter{sim::Model::fromDescription(models::buildMmm(params)), nullptr, {}};
  std::vector<int> site_ids;
  std::vector<double> weights;
  for (const MarkerMapping& m : mapped.markers) {
    const int sid = fitter.model.siteId(m.site);
    if (sid < 0)
      throw InputError(set.name, 0, 0,
                       fmt::format("marker {}: the MMM model has no site '{}' (sites: cmu_<label>, kit_<label>, score_<joint>)", m.label, m.site));
    site_ids.push_back(sid);
    weights.push_back(m.weight);
  }
  fitter.solver = std::make_unique<FrameSolver>(fitter.model, site_ids, weights, opt.prior_weight, opt.solver);
  fitter.root = rootAddresses(fitter.model);
  return fitter;
}

/// Height search around the marker-distance estimate h0: for H = h0 × {0.85 … 1.05} a short
/// calibration (≤ 20 frames, 2 rounds); the H whose calibrated frames fit with the lowest mean
/// marker RMS wins. Always solved with the LM solver.
double searchHeight(const c3d::Capture& capture, const MarkerSet& set, const MappedMarkers& mapped, long i0, long i1,
                    const FitOptions& opt, double h0) {
  FitOptions quick = opt;
  quick.solver = Solver::Lm;  // a modelling step: the fast solver whichever fits the motion
  quick.calibration_frames = std::min(opt.calibration_frames, 20);
  quick.calibration_rounds = 2;
  double best_h = h0, best_rms = std::numeric_limits<double>::infinity();
  for (double factor : {0.85, 0.90, 0.95, 1.0, 1.05}) {
    const double h = h0 * factor;
    if (h < 0.5 || h > 2.5) continue;
    Fitter fitter = makeFitter(h, set, mapped, quick);
    std::vector<Eigen::Vector3d> offset_m(mapped.markers.size(), Eigen::Vector3d::Zero());
    double rms = 0.0;
    calibrate(*fitter.solver, capture, mapped, fitter.root, i0, i1, quick, offset_m, &rms);
    if (rms < best_rms) best_rms = rms, best_h = h;
  }
  return best_h;
}

}  // namespace

const char* solverName(Solver solver) { return solver == Solver::Lm ? "lm" : "ceres"; }

Solver parseSolver(const std::string& name) {
  if (name == "lm") return Solver::Lm;
  if (name == "ceres") return Solver::Ceres;
  throw UsageError("unknown solver '" + name + "' (lm, ceres)");
}

Stats statsOf(std::vector<double> v) {
  Stats s;
  if (v.empty()) return s;
  std::sort(v.begin(), v.end());
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / static_cast<double>(v.size());
  const size_t n = v.size();
  s.median = n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(n)));
  s.p95 = v[std::clamp<size_t>(rank, 1, n) - 1];
  s.max = v.back();
  return s;
}

namespace {

// Lost track in the final pass: the frame's marker RMS is over kLostTrackRms_m and either grew
// to kLostTrackGrowth times the previous frame's (e.g. after a long gap) or kReinitEveryFrames
// frames passed since the last attempt; then the root is re-initialised rigidly and the better
// fit kept.
constexpr double kLostTrackRms_m = 0.05;
constexpr double kLostTrackGrowth = 1.5;
constexpr long kReinitEveryFrames = 30;

struct FrameRange {
  long i0 = 0, i1 = 0;  ///< capture frame indices, inclusive
  long count() const { return i1 - i0 + 1; }
};

FrameRange fitFrameRange(const c3d::Capture& capture, const FitOptions& opt) {
  const long first = opt.first_frame < 0 ? capture.first_frame : opt.first_frame;
  const long last = opt.last_frame < 0 ? capture.last_frame : opt.last_frame;
  const auto i0 = capture.frameIndex(first), i1 = capture.frameIndex(last);
  if (!i0 || !i1 || *i1 < *i0)
    throw UsageError(fmt::format("frames {}:{} are not inside the file's frames {}..{}", first, last, capture.first_frame, capture.last_frame));
  return {*i0, *i1};
}

/// The body height: given, or estimated from marker distances and refined by the height search.
void chooseHeight(const c3d::Capture& capture, const MarkerSet& set, const MappedMarkers& mapped, FrameRange range, const FitOptions& opt,
                  FitResult& result) {
  result.height_m = opt.height_m;
  if (result.height_m <= 0) {
    result.height_m = estimateHeight(capture, set);
    result.height_estimated = result.height_m > 0;
    if (result.height_m <= 0) result.height_m = kDefaultBodyHeight_m;  // the markers give no estimate
  }
  result.height_estimate_m = result.height_m;
  if (result.height_estimated && opt.search_height && opt.calibrate) {
    result.height_m = searchHeight(capture, set, mapped, range.i0, range.i1, opt, result.height_m);
    result.height_searched = true;
  }
}

/// The final pass's sequential fit: the first frame without history, then each frame from the
/// constant-velocity prediction of the previous one, with re-initialisation when track is lost.
class SequentialFit {
 public:
  SequentialFit(FrameSolver& solver, const MappedMarkers& mapped, const RootAddresses& root, const FitOptions& opt,
                std::pair<long, Eigen::VectorXd> calibrated_pose)
      : solver_(solver), mapped_(mapped), root_(root), opt_(opt), calibrated_(std::move(calibrated_pose)) {
    const int nq = solver.nq(), n = solver.markerCount();
    q_ = Eigen::VectorXd::Zero(nq), q_try_.resize(nq), q_prev_.resize(nq), q_velocity_ = Eigen::VectorXd::Zero(nq);
    err_m_.resize(n), err_try_.resize(n);
  }

  /// Fits capture frame f (row = f − i0) to the targets; afterwards q() and errors_m() hold the
  /// solution and its marker distances.
  FrameSolver::Result fit(long f, long row, const Eigen::Matrix3Xd& targets, const std::vector<char>& visible) {
    FrameSolver::Result sr;
    if (!started_) {
      // The calibration's pose of this frame, when it fitted it, is one of the starts.
      const Eigen::VectorXd* known = calibrated_.first == f ? &calibrated_.second : nullptr;
      started_ = fitWithoutHistory(solver_, mapped_, root_, targets, visible, {Eigen::VectorXd::Zero(solver_.nq())}, known,
                                   opt_.first_frame_iterations, q_, sr);
      markerErrors(solver_, q_, targets, visible, err_m_);
      return sr;
    }
    // Start from the constant-velocity prediction; the prior still pulls towards the previous frame.
    q_prev_ = q_;
    if (opt_.extrapolate) q_ += q_velocity_;
    sr = solver_.solve(targets, visible, q_prev_, q_, opt_.max_iterations);
    markerErrors(solver_, q_, targets, visible, err_m_);
    const double rms_m = rmsOf(err_m_, visible);
    if (rms_m > kLostTrackRms_m && (rms_m > kLostTrackGrowth * previous_rms_m_ || row - last_reinit_row_ >= kReinitEveryFrames)) {
      last_reinit_row_ = row;
      FrameSolver::Result s2;
      if (fitWithoutHistory(solver_, mapped_, root_, targets, visible, {q_prev_}, nullptr, opt_.first_frame_iterations, q_try_, s2)) {
        markerErrors(solver_, q_try_, targets, visible, err_try_);
        if (rmsOf(err_try_, visible) < rms_m) q_ = q_try_, sr = s2, err_m_ = err_try_;
      }
    }
    q_velocity_ = q_ - q_prev_;
    return sr;
  }

  /// After a frame: remember its RMS for the lost-track test (frames with visible markers only).
  void frameDone(int visible_count, const std::vector<char>& visible) {
    if (visible_count) previous_rms_m_ = rmsOf(err_m_, visible);
  }

  const Eigen::VectorXd& q() const { return q_; }
  const Eigen::VectorXd& errors_m() const { return err_m_; }

 private:
  FrameSolver& solver_;
  const MappedMarkers& mapped_;
  const RootAddresses& root_;
  const FitOptions& opt_;
  std::pair<long, Eigen::VectorXd> calibrated_;
  bool started_ = false;
  double previous_rms_m_ = 0.0;
  long last_reinit_row_ = -1000;
  Eigen::VectorXd q_, q_try_, q_prev_, q_velocity_, err_m_, err_try_;
};

/// Per-marker error sums of the final pass, for the per-marker summary.
struct MarkerErrorTotals {
  std::vector<double> sum_mm;
  std::vector<int> count;
};

/// The frame's statistics: RMS, max and the three worst markers; adds to the per-marker totals.
void recordFrameErrors(const MappedMarkers& mapped, const Eigen::VectorXd& err_m, const std::vector<char>& visible, FrameFit& ff,
                       MarkerErrorTotals& totals) {
  ff.rms_mm = rmsOf(err_m, visible) * 1e3;
  ff.max_mm = ff.visible ? err_m.maxCoeff() * 1e3 : 0.0;
  std::array<int, 3> worst{-1, -1, -1};
  for (int k = 0; k < err_m.size(); ++k) {
    if (!visible[static_cast<size_t>(k)]) continue;
    totals.sum_mm[static_cast<size_t>(k)] += err_m[k] * 1e3;
    ++totals.count[static_cast<size_t>(k)];
    for (int w = 0; w < 3; ++w) {
      if (worst[static_cast<size_t>(w)] < 0 || err_m[k] > err_m[worst[static_cast<size_t>(w)]]) {
        for (int s = 2; s > w; --s) worst[static_cast<size_t>(s)] = worst[static_cast<size_t>(s - 1)];
        worst[static_cast<size_t>(w)] = k;
        break;
      }
    }
  }
  ff.worst.clear();
  for (int w : worst)
    if (w >= 0) ff.worst.push_back({mapped.markers[static_cast<size_t>(w)].label, err_m[w] * 1e3});
}

/// The result's summaries: RMS and max over the frames, and per marker.
void summarise(const MappedMarkers& mapped, const std::vector<Eigen::Vector3d>& offset_m, const MarkerErrorTotals& totals, FitResult& result) {
  std::vector<double> rms, mx;
  for (const FrameFit& ff : result.frames)
    if (ff.visible > 0) rms.push_back(ff.rms_mm), mx.push_back(ff.max_mm);
  result.rms_mm = statsOf(rms);
  result.max_mm = statsOf(mx);
  for (size_t k = 0; k < mapped.markers.size(); ++k) {
    MarkerSummary s;
    s.label = mapped.markers[k].label;
    s.site = mapped.markers[k].site;
    s.calibration_offset_mm = offset_m[k] * 1e3;
    s.seen_frames = totals.count[k];
    s.mean_error_mm = s.seen_frames ? totals.sum_mm[k] / s.seen_frames : 0.0;
    result.markers.push_back(s);
  }
}

}  // namespace

FitResult fitCapture(const c3d::Capture& capture, const MarkerSet& set, const FitOptions& opt) {
  if (capture.frameCount() <= 0 || capture.pointCount() == 0) throw InputError(capture.source, 0, 0, "the file holds no marker frames");
  const FrameRange range = fitFrameRange(capture, opt);
  FitResult result;
  const MappedMarkers mapped = detail::mapMarkers(capture, set);
  result.unmapped_labels = mapped.unmapped;
  const int n = static_cast<int>(mapped.markers.size());
  checkRequiredLabels(capture, set, mapped);

  const auto t_setup = Clock::now();
  chooseHeight(capture, set, mapped, range, opt, result);
  result.solver = opt.solver;
  Fitter fitter = makeFitter(result.height_m, set, mapped, opt);
  FrameSolver& solver = *fitter.solver;

  // Calibration: marker offsets from a few frames.
  std::vector<Eigen::Vector3d> offset_m(static_cast<size_t>(n), Eigen::Vector3d::Zero());
  const auto t_cal = Clock::now();
  const double cpu_cal = threadCpuSeconds();
  result.setup_seconds = seconds(t_setup, t_cal);
  std::pair<long, Eigen::VectorXd> calibrated_pose{-1, Eigen::VectorXd()};
  if (opt.calibrate) {
    calibrated_pose = calibrate(solver, capture, mapped, fitter.root, range.i0, range.i1, opt, offset_m);
    result.calibrated = true;
  }
  result.calibration_seconds = seconds(t_cal, Clock::now());
  result.calibration_cpu_seconds = threadCpuSeconds() - cpu_cal;

  // Final pass, frame by frame.
  const sim::QposMap qmap(mmmLayout(), fitter.model);
  result.motion = Motion(mmmLayout(), static_cast<int>(range.count()));
  result.frames.resize(static_cast<size_t>(range.count()));
  Eigen::Matrix3Xd targets(3, n);
  std::vector<char> visible(static_cast<size_t>(n), 0);
  Eigen::VectorXd layout_vec(mmmLayout()->dof());
  MarkerErrorTotals totals{std::vector<double>(static_cast<size_t>(n), 0.0), std::vector<int>(static_cast<size_t>(n), 0)};
  SequentialFit sequential(solver, mapped, fitter.root, opt, std::move(calibrated_pose));
  const auto t_fit = Clock::now();
  const double cpu_fit = threadCpuSeconds();
  for (long f = range.i0; f <= range.i1; ++f) {
    const long row = f - range.i0;
    FrameFit& ff = result.frames[static_cast<size_t>(row)];
    ff.frame_number = capture.first_frame + f;
    ff.time_ms = static_cast<double>(row) * 1000.0 / (capture.rate_hz > 0 ? capture.rate_hz : 1.0);
    ff.visible = detail::framePositions(capture, mapped, f, targets, visible);
    const FrameSolver::Result sr = sequential.fit(f, row, targets, visible);
    ff.iterations = sr.iterations;
    ff.converged = sr.converged;
    recordFrameErrors(mapped, sequential.errors_m(), visible, ff, totals);
    sequential.frameDone(ff.visible, visible);
    qmap.fromQpos(sequential.q().data(), layout_vec.data());
    result.motion.frames.row(row) = layout_vec.transpose();
    result.motion.timestamps_ms[static_cast<size_t>(row)] = ff.time_ms;
    if (opt.progress) opt.progress(row + 1, range.count());
  }
  result.fit_seconds = seconds(t_fit, Clock::now());
  result.fit_cpu_seconds = threadCpuSeconds() - cpu_fit;
  summarise(mapped, offset_m, totals, result);
  return result;
}

}  // namespace mmmsim::markerfit

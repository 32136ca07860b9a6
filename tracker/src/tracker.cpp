#include "mmmsim/tracker/tracker.hpp"

#include <algorithm>
#include <limits>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cmath>
#include <numbers>
#include <opencv2/calib3d.hpp>
#include <opencv2/imgproc.hpp>

#include "mmmsim/core/rotation.hpp"
#include "mmmsim/tracker/arm_ik.hpp"
#include "mmmsim/tracker/cut_planes.hpp"

namespace mmmsim::tracker {

namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

// Root (hip-joint) height above the floor as a fraction of H (KIT reference model).
constexpr double kRootHeightFraction = 0.530;
// Subject height assumed when nothing measures it (m), and the range of the first-frame estimate.
constexpr double kDefaultHeight_m = 1.75;
constexpr double kMinHeight_m = 1.3, kMaxHeight_m = 2.2;
// A skin blob at least this fraction of H across can be a head that a neck blob merges into.
constexpr double kMinHeadSizeFraction = 0.08;
// First-frame search: with no head blob the head is assumed this far along the left camera's axis.
constexpr double kUnseenHeadDistance_m = 2.5;
// Scatter of the first particles around the standing hypothesis: base position, base tilts (BTx,
// BTy), base turn (BTz), target noise of a measured hand, angles of an arm without one.
constexpr double kFirstTranslationSigma_m = 0.03;
constexpr double kFirstTiltSigma_rad = 0.05;
constexpr double kFirstTurnSigma_rad = 0.5;
constexpr double kFirstHandTargetSigma_m = 0.02;
constexpr double kFirstArmSigma_rad = 0.4;
// Layer noise decay of the first-frame annealing (wider than tracking's).
constexpr double kFirstLayerNoiseDecay = 0.8;
// Frames over which the first frame's height and sleeve decisions are reviewed (Tracker::
// reviewSubject): on the first frame alone a crouching subject's foreshortened bare forearms looked
// like hands, and its lowered head made it 11 % shorter. A height that changes by less than the
// fraction is kept.
constexpr int kSubjectReviewFrames = 30;
constexpr double kHeightChangeFraction = 0.02;

// Streams of the counter-based generator.
enum Stream : std::uint64_t { kStreamPredict = 1, kStreamIk = 2, kStreamResample = 3, kStreamLayer = 16, kStreamInit = 1000, kStreamRecover = 2000 };

Eigen::Matrix3d yawFrameFacing(const Eigen::Vector3d& forward_world) {
  Eigen::Vector3d f = forward_world;
  f.z() = 0;
  if (f.norm() < 1e-9) f = Eigen::Vector3d::UnitY();
  f.normalize();
  Eigen::Matrix3d R;
  R.col(1) = f;
  R.col(2) = Eigen::Vector3d::UnitZ();
  R.col(0) = f.cross(Eigen::Vector3d::UnitZ());
  return R;
}

// Of the two Euler solutions and their 2π shifts, the one nearest to `near`.
Eigen::Vector3d nearestEuler(const Eigen::Matrix3d& R, const Eigen::Vector3d& near) {
  const EulerSolutions sol = decomposeEuler(kXZY, R);
  Eigen::Vector3d best = sol.solution[0];
  double best_d = 1e300;
  for (const Eigen::Vector3d& s : sol.solution) {
    Eigen::Vector3d c = s;
    for (int k = 0; k < 3; ++k) c[k] = near[k] + wrapAngle(c[k] - near[k]);
    const double d = (c - near).squaredNorm();
    if (d < best_d) {
      best_d = d;
      best = c;
    }
  }
  return best;
}

}  // namespace

HmcState defaultNoise() {
  HmcState s;
  s << 0.010, 0.010, 0.008,  // base translation (m)
      0.015, 0.025, 0.015,   // base rotation (rad)
      0.06, 0.06, 0.06, 0.06,
      0.06, 0.06, 0.06, 0.06;
  return s;
}

namespace {
// The options as the tracker uses them: zero noise = the default, counts at least 1.
TrackerOptions normalised(TrackerOptions o) {
  if (o.noise.isZero()) o.noise = defaultNoise();
  o.particles = std::max(o.particles, 1);
  o.layers = std::max(o.layers, 1);
  o.threads = std::max(o.threads, 1);
  return o;
}
}  // namespace

Tracker::Tracker(StereoRig rig, TrackerOptions options, GeometryFactory geometry)
    : rig_(std::move(rig)), options_(normalised(std::move(options))), factory_(std::move(geometry)), skin_(options_.skin) {
  obs_.rig = &rig_;
  pool_ = std::make_unique<ThreadPool>(options_.threads);
  // OpenCV's own worker threads would compete with the pool (it processes the two images in parallel).
  if (options_.opencv_single_thread) cv::setNumThreads(0);
  if (options_.height_m) setGeometry(*options_.height_m);
  mean_.setZero();
  previous_mean_.setZero();
  last_output_.setZero();
  if (rig_.distorted) {
    for (int c = 0; c < 2; ++c)
      cv::initUndistortRectifyMap(rig_.K[c], rig_.D[c], cv::Mat(), rig_.K[c], cv::Size(rig_.camera[c].width, rig_.camera[c].height),
                                  CV_16SC2, undistort_map_[c][0], undistort_map_[c][1]);
  }
}

void Tracker::setGeometry(double height_m) {
  geometry_ = factory_(height_m);
  lower_ = geometry_.lower;
  upper_ = geometry_.upper;
  // Base angles relative to the reference yaw: tilts within ±90°, turns within ±180°.
  lower_.segment<3>(kBTx) << -0.5 * std::numbers::pi, -std::numbers::pi, -0.5 * std::numbers::pi;
  upper_.segment<3>(kBTx) << 0.5 * std::numbers::pi, std::numbers::pi, 0.5 * std::numbers::pi;
}

HmcState Tracker::toHmc(const HmcState& internal) const {
  HmcState q = internal;
  const Eigen::Matrix3d R_world_torso = R_world_ref_ * composeEuler(kXZY, internal.segment<3>(kBTx));
  q.segment<3>(kBTx) = nearestEuler(R_world_torso, last_output_.segment<3>(kBTx));
  return q;
}

HmcState Tracker::fromHmc(const HmcState& hmc) const {
  HmcState q = hmc;
  const Eigen::Matrix3d R_world_torso = composeEuler(kXZY, hmc.segment<3>(kBTx));
  q.segment<3>(kBTx) = nearestEuler(R_world_ref_.transpose() * R_world_torso, Eigen::Vector3d::Zero());
  return q;
}

void Tracker::preprocess(const cv::Mat& left, const cv::Mat& right, FrameResult& out) {
  const cv::Mat* input[2] = {&left, &right};
  for (int c = 0; c < 2; ++c) {
    if (input[c]->empty() || input[c]->type() != CV_8UC3) throw std::invalid_argument("tracker: images must be 8-bit BGR");
    if (input[c]->cols != rig_.camera[c].width || input[c]->rows != rig_.camera[c].height)
      throw std::invalid_argument("tracker: image size differs from the calibration");
  }
  pool_->parallelFor(2, [&](int c) {
    const cv::Mat* img = input[c];
    if (rig_.distorted) {
      cv::remap(*input[c], undistorted_[c], undistort_map_[c][0], undistort_map_[c][1], cv::INTER_LINEAR);
      img = &undistorted_[c];
    }
    obs_.gradient[c].compute(*img, options_.gradient);
    blobs_[c] = findSkinBlobs(*img, skin_, skin_scratch_[c]);
    if (options_.disparity.enabled) cv::cvtColor(*img, gray_[c], cv::COLOR_BGR2GRAY);
  });
  if (options_.common_view) cropToCommonView(rig_, blobs_[0], blobs_[1], skin_scratch_[0].labels, skin_scratch_[1].labels);
  stereo_ = matchStereoBlobs(rig_, blobs_[0], blobs_[1], options_.stereo);
  mergeNecks(stereo_, rig_, kMinHeadSizeFraction * (initialised_ ? geometry_.height_m : kDefaultHeight_m));
  out.blobs_left = static_cast<int>(blobs_[0].size());
  out.blobs_right = static_cast<int>(blobs_[1].size());
  out.stereo_blobs = static_cast<int>(stereo_.size());
  labelMeasurement(input, out);
  // The head's depth from the alignment of its whole region instead of the two centroids (the
  // torso depth hangs on it; a head fragment seen in one image only moved it by 0.15 m).
  Measurement& m = obs_.measurement;
  if (options_.disparity.enabled && m.valid[kHead] && m.blob[kHead] >= 0) {
    std::vector<StereoBlob> head{stereo_[static_cast<size_t>(m.blob[kHead])]};
    refineDisparities(rig_, gray_[0], gray_[1], skin_scratch_[0].labels, head, options_.disparity);
    if (head[0].refined) m.p_world_m[kHead] = head[0].p_world_m;
  }
  if (options_.hand_tips && initialised_ && geometry_.short_sleeves) {
    for (Side side : kSides) {
      const int e = handEntity(side);
      if (!m.valid[e] || m.blob[e] < 0 || m.merged[side]) continue;
      const ForearmEnds ends = measureForearmEnds(rig_, stereo_[static_cast<size_t>(m.blob[e])], skin_scratch_[0].labels,
                                                  skin_scratch_[1].labels, predicted_pose_.p_world_elbow_m[side], options_.hand_tip);
      m.tip_valid[side] = ends.distal;
      m.p_world_tip_m[side] = ends.p_world_distal_m;
      m.elbow_valid[side] = ends.proximal;
      m.p_world_elbow_end_m[side] = ends.p_world_proximal_m;
    }
  }
  // Hand blobs cut by a border: the planes that cut them (the distance cue compares their centroid
  // with the model's skin in view; no IK proposals from them).
  for (Side side : kSides) {
    if (!initialised_ || !options_.cut_hands) break;
    const int e = handEntity(side);
    if (!m.valid[e] || m.blob[e] < 0 || m.merged[side]) continue;
    const StereoBlob& sb = stereo_[static_cast<size_t>(m.blob[e])];
    const int border = options_.hand_tip.border_px;
    bool column = false;
    int n = appendCutPlanes(sb.left, rig_.camera[0], border, m.cut_plane[side], 0, &column);
    n = appendCutPlanes(sb.right, rig_.camera[1], border, m.cut_plane[side], n, &column);
    m.cut_by_column[side] = column;
    m.cut_planes[side] = n;
    m.cut[e] = n > 0;
  }
  // Hands that have left the common view: no blob, predicted outside an image.
  for (Side side : kSides) {
    if (!initialised_) break;
    const Eigen::Vector3d& p = predicted_pose_.p_world_hand_m[side];
    m.out_of_view[side] = !m.valid[handEntity(side)] &&
                          !(rig_.camera[0].inImage(rig_.camera[0].project(p)) && rig_.camera[1].inImage(rig_.camera[1].project(p)));
    m.held_depth_m[side] = held_depth_m_[side];
  }
  setDepthUncertainty(obs_.measurement, rig_, options_.disparity_sigma_px);
}

void Tracker::labelMeasurement(const cv::Mat* const input[2], FrameResult& out) {
  if (initialised_) {
    HmcState predicted = mean_;
    if (have_previous_mean_) predicted += options_.velocity_gain * (mean_ - previous_mean_);
    HmcPose& pose = predicted_pose_;
    forwardKinematics(geometry_, predicted, pose, R_world_ref_);
    ArmReach reach;
    reach.p_world_shoulder_m = pose.p_world_shoulder_m;
    reach.right_world = pose.R(Segment::Torso).col(0);
    reach.reach_m = geometry_.upper_arm_m + geometry_.handCueFromElbow();
    obs_.measurement = labelWithPrior(stereo_, entityPoints(pose), options_.labels, reach);
  } else {
    obs_.measurement = labelWithoutPrior(stereo_, rig_, options_.labels);
    const Measurement& m0 = obs_.measurement;
    if (options_.split_skin_colour && (!m0.valid[kHead] || (!m0.valid[kLeftHand] && !m0.valid[kRightHand]))) splitSkinColour(input);
    // Narrow the skin colour to this person's (the head blob's) and look again.
    if (options_.adapt_skin_colour && obs_.measurement.valid[kHead]) {
      const StereoBlob& head = stereo_[static_cast<size_t>(obs_.measurement.blob[kHead])];
      Blob reference = head.left;
      reference.mean_hue = 0.5 * (head.left.mean_hue + head.right.mean_hue);
      reference.mean_sat = 0.5 * (head.left.mean_sat + head.right.mean_sat);
      reference.sd_hue = std::max(head.left.sd_hue, head.right.sd_hue);
      reference.sd_sat = std::max(head.left.sd_sat, head.right.sd_sat);
      skin_ = adaptedSkinOptions(skin_, reference);
      segmentAndLabelFirst(input, skin_);
      out.blobs_left = static_cast<int>(blobs_[0].size());
      out.blobs_right = static_cast<int>(blobs_[1].size());
      out.stereo_blobs = static_cast<int>(stereo_.size());
    }
  }
}

void Tracker::segmentAndLabelFirst(const cv::Mat* const input[2], const SkinOptions& skin) {
  for (int c = 0; c < 2; ++c) blobs_[c] = findSkinBlobs(rig_.distorted ? undistorted_[c] : *input[c], skin, skin_scratch_[c]);
  if (options_.common_view) cropToCommonView(rig_, blobs_[0], blobs_[1], skin_scratch_[0].labels, skin_scratch_[1].labels);
  stereo_ = matchStereoBlobs(rig_, blobs_[0], blobs_[1], options_.stereo);
  mergeNecks(stereo_, rig_, kMinHeadSizeFraction * kDefaultHeight_m);
  obs_.measurement = labelWithoutPrior(stereo_, rig_, options_.labels);
}

void Tracker::splitSkinColour(const cv::Mat* const input[2]) {
  // The clusters of the generic rule's pixels in the left image (its mask, HSV and components are
  // in the scratch).
  const cv::Mat hsv = skin_scratch_[0].hsv.clone(), mask = skin_scratch_[0].mask.clone();
  const cv::Mat generic_labels = skin_scratch_[0].labels.clone(), generic_stats = skin_scratch_[0].stats.clone();
  // A head is the top of the person: its blob must reach the top of the generic region it lies in
  // (within half its own height). A skin-coloured shirt's cluster otherwise passes its chest off as
  // a head (the real head sits on top of the same generic region).
  auto headOnTop = [&](const Measurement& m) {
    if (!m.valid[kHead]) return false;
    const Blob& head = stereo_[static_cast<size_t>(m.blob[kHead])].left;
    const cv::Mat& labels = skin_scratch_[0].labels;
    for (int y = head.box.y; y < head.box.y + head.box.height; ++y)
      for (int x = head.box.x; x < head.box.x + head.box.width; ++x) {
        if (labels.at<int>(y, x) != head.label) continue;
        const int g = generic_labels.at<int>(y, x);
        if (g <= 0) continue;
        return head.box.y - generic_stats.at<int>(g, cv::CC_STAT_TOP) <= head.box.height / 2;
      }
    return false;
  };
  auto score = [&](const Measurement& m) { return headOnTop(m) ? 10 + m.valid[kLeftHand] + m.valid[kRightHand] : 0; };
  int best_score = score(obs_.measurement);
  const SkinOptions generic = skin_;
  std::optional<SkinOptions> best;
  for (int k = 2; k <= 3; ++k) {
    const std::vector<ColourCluster> clusters = skinColourClusters(hsv, mask, k);
    for (int j = 0; j < static_cast<int>(clusters.size()); ++j) {
      const SkinOptions candidate = clusterSkinOptions(generic, clusters, j);
      segmentAndLabelFirst(input, candidate);
      const int s = score(obs_.measurement);
      if (s > best_score) {
        best_score = s;
        best = candidate;
      }
    }
  }
  if (best) skin_ = *best;
  segmentAndLabelFirst(input, skin_);
}

void Tracker::evaluate(std::vector<HmcState>& particles) {
  const int n = static_cast<int>(particles.size());
  for (auto& e : part_energy_) e.resize(particles.size());
  total_energy_.resize(particles.size());
  pool_->parallelFor(n, [&](int i) {
    HmcPose pose;
    forwardKinematics(geometry_, particles[static_cast<size_t>(i)], pose, R_world_ref_);
    EnergyParts parts;
    total_energy_[static_cast<size_t>(i)] = evaluateEnergy(geometry_, pose, obs_, options_.cues, &parts);
    for (int p = 0; p < kPartCount; ++p) part_energy_[p][static_cast<size_t>(i)] = parts.part[p];
  });
}

void Tracker::weigh() {
  if (options_.partitioned) {
    for (int p = 0; p < kPartCount; ++p) annealingWeights(part_energy_[p], options_.ess_fraction, 1e6, part_weight_[p]);
  } else {
    annealingWeights(total_energy_, options_.ess_fraction, 1e6, part_weight_[0]);
    part_weight_[1] = part_weight_[2] = part_weight_[0];
  }
}

namespace {
// The DoF of each energy part: torso 0–5, left arm 6–9, right arm 10–13.
constexpr int kPartFirst[kPartCount] = {0, kLSx, kRSx};
constexpr int kPartSize[kPartCount] = {6, 4, 4};
}  // namespace

void Tracker::resample(int count, std::uint64_t stream) {
  scratch_.resize(static_cast<size_t>(count));
  for (int p = 0; p < kPartCount; ++p) {
    // Without partitioning all parts share one index set (the whole particle is copied).
    const bool own = options_.partitioned || p == 0;
    if (own) {
      CounterRng rng(options_.seed, static_cast<std::uint64_t>(frame_), stream, static_cast<std::uint64_t>(p));
      systematicResample(part_weight_[p], count, rng.uniform(), indices_);
    }
    for (int i = 0; i < count; ++i)
      scratch_[static_cast<size_t>(i)].segment(kPartFirst[p], kPartSize[p]) =
          particles_[static_cast<size_t>(indices_[static_cast<size_t>(i)])].segment(kPartFirst[p], kPartSize[p]);
  }
  particles_.swap(scratch_);
}

HmcState Tracker::estimate() const {
  HmcState m = HmcState::Zero();
  const double k = options_.mode_radius_sigmas;
  for (int p = 0; p < kPartCount; ++p) {
    const std::vector<double>& w = part_weight_[p];
    if (k <= 0) {
      for (size_t i = 0; i < particles_.size(); ++i) m.segment(kPartFirst[p], kPartSize[p]) += w[i] * particles_[i].segment(kPartFirst[p], kPartSize[p]);
      continue;
    }
    // The weighted mean of the mode around the heaviest particle: particles whose DoF of this part
    // all lie within k diffusion σ of it. Several IK branches or a split swarm would otherwise be
    // averaged into a pose that none of them has (an arm between two Euler branches).
    const size_t best = static_cast<size_t>(std::max_element(w.begin(), w.end()) - w.begin());
    const auto centre = particles_[best].segment(kPartFirst[p], kPartSize[p]);
    Eigen::Matrix<double, 6, 1> sum = Eigen::Matrix<double, 6, 1>::Zero();
    double total = 0;
    for (size_t i = 0; i < particles_.size(); ++i) {
      const auto q = particles_[i].segment(kPartFirst[p], kPartSize[p]);
      bool inside = true;
      for (int d = 0; d < kPartSize[p] && inside; ++d)
        inside = std::abs(q[d] - centre[d]) <= k * options_.noise[kPartFirst[p] + d];
      if (!inside) continue;
      sum.head(kPartSize[p]) += w[i] * q;
      total += w[i];
    }
    m.segment(kPartFirst[p], kPartSize[p]) = sum.head(kPartSize[p]) / total;
  }
  return m;
}

void Tracker::diffuse(std::vector<HmcState>& particles, double factor, std::uint64_t stream, bool ik) const {
  const int n = static_cast<int>(particles.size());
  const bool use_ik = ik && options_.ik_sampling && options_.ik_fraction > 0 && obs_.measurement.count() > 0;
  const int take = static_cast<int>(std::lround(std::clamp(options_.ik_fraction, 0.0, 1.0) * 1000));
  // An arm whose hand blob a side border cuts with its far end unmeasured: the forearm's pointing
  // towards or away from the camera is not observed; less diffusion keeps it near its prediction.
  HmcState noise = options_.noise;
  for (Side side : kSides) {
    const int e = handEntity(side);
    if (obs_.measurement.cut_by_column[side] && obs_.measurement.valid[e] && !obs_.measurement.tip_valid[side])
      noise.segment<4>(shoulderIndex(side)) *= options_.cut_arm_noise_factor;
    if (obs_.measurement.out_of_view[side]) noise.segment<4>(shoulderIndex(side)) *= options_.out_of_view_arm_noise_factor;
  }
  pool_->parallelFor(n, [&](int i) {
    CounterRng rng(options_.seed, static_cast<std::uint64_t>(frame_), stream, static_cast<std::uint64_t>(i));
    HmcState& q = particles[static_cast<size_t>(i)];
    for (int d = 0; d < kHmcDof; ++d) q[d] += factor * noise[d] * rng.normal();
    q = q.cwiseMax(lower_).cwiseMin(upper_);
    // The IK share (spread evenly over the index range): arms re-solved for the measured hands.
    if (use_ik && (i * take) % 1000 < take) proposeByIk(q, rng, factor);
  });
}

void Tracker::proposeByIk(HmcState& q, CounterRng& rng, double factor) const {
  const Measurement& m = obs_.measurement;
  HmcPose pose;
  forwardKinematics(geometry_, q, pose, R_world_ref_);
  Eigen::Vector3d shift = Eigen::Vector3d::Zero();
  const double s = options_.ik_target_sigma_m * factor;
  // Only parts that have lost their measurement are re-solved: near it, the cues do better than a
  // proposal built on the (biased) blob centroid.
  if (m.valid[kHead] && (pose.p_world_head_cue_m - m.p_world_m[kHead]).norm() > options_.ik_gate_m) {
    const Eigen::Vector3d target = m.p_world_m[kHead] + s * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    shift = target - pose.p_world_head_cue_m;
    q.head<3>() += shift;
  }
  const Eigen::Matrix3d& R_world_torso = pose.R(Segment::Torso);
  for (Side side : kSides) {
    const int e = handEntity(side);
    if (!m.valid[e] || m.cut[e] || m.merged[side]) continue;
    // With a measured hand tip (short sleeves) the tip is the IK target: the centroid alone leaves
    // the forearm free to point towards or away from the camera.
    const bool tip = m.tip_valid[side];
    // A blob that is a piece of this particle's skin is the image of its nearest point (partial_skin.hpp).
    SkinBlobObservation blob = skinBlobObservation(m, e, rig_.camera[0].p_world_centre_m - shift,
                                                   options_.cues.distance_sigma_m * options_.cues.distance_sigma_m);
    blob.p_world_m -= shift;
    const std::optional<double> z = partialSkinPoint(geometry_, pose, side, blob, options_.cues.partial_skin);
    const Eigen::Vector3d cue =
        z ? Eigen::Vector3d(pose.p_world_elbow_m[side] + *z * pose.R(forearm(side)).col(2)) : pose.p_world_hand_cue_m[side];
    // The forearm point IK puts at the target (0: the skin centroid).
    double point_from_elbow_m = 0.0;
    if (tip)
      point_from_elbow_m = -geometry_.p_forearm_hand_tip_cue_m.z();
    else if (z)
      point_from_elbow_m = std::max(-*z, 1e-3);
    const bool off = (cue + shift - m.p_world_m[e]).norm() > options_.ik_gate_m ||
                     (tip && (pose.p_world_hand_tip_cue_m[side] + shift - m.p_world_tip_m[side]).norm() > options_.ik_gate_m);
    if (!off) continue;
    const Eigen::Vector3d& point = tip ? pose.p_world_hand_tip_cue_m[side] : cue;
    const Eigen::Vector3d shoulder = pose.p_world_shoulder_m[side] + shift;
    const double swivel_now = swivelAngle(R_world_torso, pose.p_world_shoulder_m[side], pose.p_world_elbow_m[side], point);
    const double swivel = swivel_now + factor * options_.ik_swivel_sigma_rad * rng.normal();
    const Eigen::Vector3d target = (tip ? m.p_world_tip_m[side] : m.p_world_m[e]) + s * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    const ArmIkResult ik = solveArmIk(geometry_, side, R_world_torso, shoulder, target, swivel, q, point_from_elbow_m);
    q.segment<3>(shoulderIndex(side)) = ik.shoulder_xzy;
    q[elbowIndex(side)] = ik.elbow;
  }
  q = q.cwiseMax(lower_).cwiseMin(upper_);
}

void Tracker::anneal(int layers, std::uint64_t stream, double noise_decay) {
  for (int l = 0; l < layers; ++l) {
    evaluate(particles_);
    weigh();
    if (l == layers - 1) break;
    resample(static_cast<int>(particles_.size()), stream + kStreamResample + 10 * l);
    diffuse(particles_, std::pow(noise_decay, l + 1), stream + kStreamLayer + 10 * l, options_.ik_in_layers);
  }
}

namespace {

// Extent (m) of the left forearm segment's skin along its axis: the hand alone (long sleeves) or
// hand and forearm (short sleeves).
double skinExtentAlongForearm(const HmcGeometry& g, bool with_forearm) {
  double lo = 1e9, hi = -1e9;
  for (const Primitive& p : g.primitives) {
    if (p.segment != Segment::LeftForearm) continue;
    if (!(p.skin == Skin::Hand || (with_forearm && p.skin == Skin::Forearm))) continue;
    const double r = std::max(p.r0_m, p.r1_m);
    lo = std::min({lo, p.p0_seg_m.z() - r, p.p1_seg_m.z() - r});
    hi = std::max({hi, p.p0_seg_m.z() + r, p.p1_seg_m.z() + r});
  }
  return std::max(0.0, hi - lo);
}

}  // namespace

double Tracker::estimateHeight(const Measurement& m) const {
  double H = kDefaultHeight_m;
  if (m.valid[kHead] && rig_.world_pose_known) {
    const HmcGeometry unit = factory_(1.0);
    H = m.p_world_m[kHead].z() / (kRootHeightFraction + unit.p_torso_head_cue_m.z());
  }
  return std::clamp(H, kMinHeight_m, kMaxHeight_m);
}

std::optional<double> Tracker::meanHandBlobLength(const Measurement& m) const {
  double sum_m = 0;
  int n = 0;
  for (Side side : kSides) {
    const int e = handEntity(side);
    // A merged or cut blob's length is not the hand's.
    if (m.valid[e] && !m.merged[side] && !m.cut[e]) {
      sum_m += m.length_m[e];
      ++n;
    }
  }
  if (n == 0) return std::nullopt;
  return sum_m / n;
}

bool Tracker::sleevesLookShort(const std::vector<double>& lengths_m) const {
  if (lengths_m.empty()) return false;
  // The threshold between the two skin models' lengths is their geometric mean.
  const double threshold_m = std::sqrt(skinExtentAlongForearm(geometry_, false) * skinExtentAlongForearm(geometry_, true));
  // The upper quartile: a bare forearm seen end-on is short, but a hand alone is never long.
  std::vector<double> sorted = lengths_m;
  std::sort(sorted.begin(), sorted.end());
  return sorted[(3 * sorted.size()) / 4] > threshold_m;
}

void Tracker::reviewSubject() {
  if (frame_ > kSubjectReviewFrames) return;
  const Measurement& m = obs_.measurement;
  bool short_sleeves = geometry_.short_sleeves;
  if (!options_.short_sleeves)
    if (const std::optional<double> length_m = meanHandBlobLength(m)) {
      sleeve_lengths_m_.push_back(*length_m);
      short_sleeves = sleevesLookShort(sleeve_lengths_m_);
    }
  if (!options_.height_m && m.valid[kHead] && rig_.world_pose_known) {
    head_heights_m_.push_back(estimateHeight(m));
    // The upper quartile: a subject crouches or leans (the head lower than standing), but does not
    // grow. A crouch on the first frame made a 1.75 m subject 1.55 m.
    std::vector<double> sorted = head_heights_m_;
    std::sort(sorted.begin(), sorted.end());
    const double height_m = sorted[(3 * sorted.size()) / 4];
    if (std::abs(height_m / geometry_.height_m - 1) > kHeightChangeFraction) {
      setGeometry(height_m);
      geometry_.updateSkinCentroids(short_sleeves);
    }
  }
  if (short_sleeves != geometry_.short_sleeves) geometry_.updateSkinCentroids(short_sleeves);
}

HmcState Tracker::standingHypothesis(const Measurement& m) {
  const PinholeCamera& left = rig_.camera[0];
  const Eigen::Vector3d p_world_head_m =
      m.valid[kHead] ? m.p_world_m[kHead] : Eigen::Vector3d(left.p_world_centre_m + kUnseenHeadDistance_m * left.R_cam_world.row(2).transpose());
  R_world_ref_ = yawFrameFacing(left.p_world_centre_m - p_world_head_m);
  HmcState q0 = HmcState::Zero();
  q0.head<3>() = p_world_head_m - R_world_ref_ * geometry_.p_torso_head_m;
  return q0;
}

void Tracker::scatterFirstParticles(const HmcState& q0, const Measurement& m) {
  const int n_init = std::max(options_.init_particles, options_.particles);
  particles_.assign(static_cast<size_t>(n_init), q0);
  for (int i = 0; i < n_init; ++i) {
    CounterRng rng(options_.seed, static_cast<std::uint64_t>(frame_), kStreamInit, static_cast<std::uint64_t>(i));
    HmcState& q = particles_[static_cast<size_t>(i)];
    q[kTx] += kFirstTranslationSigma_m * rng.normal();
    q[kTy] += kFirstTranslationSigma_m * rng.normal();
    q[kTz] += kFirstTranslationSigma_m * rng.normal();
    q[kBTx] += kFirstTiltSigma_rad * rng.normal();
    q[kBTz] += kFirstTurnSigma_rad * rng.normal();
    q[kBTy] += kFirstTiltSigma_rad * rng.normal();
    HmcPose pose;
    forwardKinematics(geometry_, q, pose, R_world_ref_);
    for (Side side : kSides) {
      const int e = handEntity(side);
      if (m.valid[e]) {
        // A measured hand: the arm solved for it, with a random swivel.
        const double swivel = 2 * std::numbers::pi * rng.uniform() - std::numbers::pi;
        const Eigen::Vector3d target = m.p_world_m[e] + kFirstHandTargetSigma_m * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
        const ArmIkResult ik = solveArmIk(geometry_, side, pose.R(Segment::Torso), pose.p_world_shoulder_m[side], target, swivel, q);
        q.segment<3>(shoulderIndex(side)) = ik.shoulder_xzy;
        q[elbowIndex(side)] = ik.elbow;
      } else {
        for (int k = 0; k < 4; ++k) q[shoulderIndex(side) + k] += kFirstArmSigma_rad * rng.normal();
      }
    }
    q = q.cwiseMax(lower_).cwiseMin(upper_);
  }
}

void Tracker::searchFirstFrame() {
  const Measurement& m = obs_.measurement;
  if (!options_.height_m) setGeometry(estimateHeight(m));
  sleeve_lengths_m_.clear();
  head_heights_m_.clear();
  if (const std::optional<double> length_m = meanHandBlobLength(m)) sleeve_lengths_m_.push_back(*length_m);
  if (m.valid[kHead] && rig_.world_pose_known) head_heights_m_.push_back(estimateHeight(m));
  geometry_.updateSkinCentroids(options_.short_sleeves ? *options_.short_sleeves : sleevesLookShort(sleeve_lengths_m_));
  searchFromMeasurement();
}

void Tracker::searchFromMeasurement() {
  const Measurement& m = obs_.measurement;
  scatterFirstParticles(standingHypothesis(m), m);
  // Wide search first: the noise of the first layers is larger than in tracking.
  anneal(options_.init_layers, kStreamInit + 100, kFirstLayerNoiseDecay);
  // Down to the tracking particle count.
  mean_ = estimate();
  resample(options_.particles, kStreamInit + 50);
  for (auto& w : part_weight_) w.assign(particles_.size(), 1.0 / static_cast<double>(particles_.size()));
}

double Tracker::headGap() const {
  if (stereo_.empty()) return -1;
  HmcPose pose;
  forwardKinematics(geometry_, mean_, pose, R_world_ref_);
  double gap_m = std::numeric_limits<double>::infinity();
  for (const StereoBlob& b : stereo_) gap_m = std::min(gap_m, (pose.p_world_head_cue_m - b.p_world_m).norm());
  return gap_m;
}

void Tracker::recover(const Measurement& free) {
  // The prior that labelled this frame's blobs is the estimate that failed: label as on frame 0.
  obs_.measurement = free;
  setDepthUncertainty(obs_.measurement, rig_, options_.disparity_sigma_px);
  searchFromMeasurement();
  anneal(options_.layers, kStreamRecover, options_.layer_noise_decay);
  mean_ = estimate();
  have_previous_mean_ = false;  // the reference yaw changed, and the old motion is no prediction
}

void Tracker::predict() {
  resample(options_.particles, kStreamResample);
  HmcState velocity = have_previous_mean_ ? HmcState(options_.velocity_gain * (mean_ - previous_mean_)) : HmcState::Zero();
  // An arm whose hand was not measured: nothing checks an extrapolation (a lost blob in view, or a
  // hand that left the view, which the out-of-view cue only keeps outside).
  for (Side side : kSides)
    if (have_previous_mean_ && !obs_.measurement.valid[handEntity(side)])
      velocity.segment<4>(shoulderIndex(side)) = options_.unmeasured_velocity_gain * (mean_ - previous_mean_).segment<4>(shoulderIndex(side));
  for (HmcState& q : particles_) q += velocity;
  diffuse(particles_, 1.0, kStreamPredict, true);
}

void Tracker::initialiseFrom(const HmcState& q, double height_m) {
  setGeometry(height_m);
  const Eigen::Matrix3d R_world_torso = composeEuler(kXZY, q.segment<3>(kBTx));
  R_world_ref_ = yawFrameFacing(R_world_torso.col(1));
  last_output_ = q;
  const HmcState internal = fromHmc(q);
  particles_.assign(static_cast<size_t>(options_.particles), internal);
  for (auto& w : part_weight_) w.assign(particles_.size(), 1.0 / static_cast<double>(particles_.size()));
  mean_ = internal;
  have_previous_mean_ = false;
  initialised_ = true;
}

FrameResult Tracker::track(const cv::Mat& left, const cv::Mat& right) {
  FrameResult out;
  const auto t0 = Clock::now();
  preprocess(left, right, out);
  out.preprocess_ms = msSince(t0);
  const auto t1 = Clock::now();
  if (!initialised_) {
    searchFirstFrame();
    anneal(options_.layers, kStreamLayer, options_.layer_noise_decay);
    mean_ = estimate();
    initialised_ = true;
    have_previous_mean_ = false;
    last_output_.setZero();
    last_output_.segment<3>(kBTx) = nearestEuler(R_world_ref_, Eigen::Vector3d::Zero());
  } else {
    const HmcState before = mean_;
    reviewSubject();
    predict();
    anneal(options_.layers, kStreamLayer, options_.layer_noise_decay);
    previous_mean_ = before;
    have_previous_mean_ = true;
    mean_ = estimate();
    if (options_.recovery.enabled) {
      out.head_gap_m = headGap();
      lost_frames_ = out.head_gap_m > options_.recovery.head_gap_m ? lost_frames_ + 1 : 0;
      if (lost_frames_ >= std::max(1, options_.recovery.frames)) {
        recover(labelWithoutPrior(stereo_, rig_, options_.labels));
        out.recovered = true;
        lost_frames_ = 0;
      }
    }
  }
  // The hand's depth relative to its shoulder while it is measured (the out-of-view hold).
  {
    HmcPose pose;
    forwardKinematics(geometry_, mean_, pose, R_world_ref_);
    for (Side side : kSides)
      if (obs_.measurement.valid[handEntity(side)])
        held_depth_m_[side] = handDepthFromShoulder(rig_.camera[0], pose, side);
  }
  out.filter_ms = msSince(t1);
  out.q = toHmc(mean_);
  last_output_ = out.q;
  forwardKinematics(geometry_, mean_, out.pose, R_world_ref_);
  out.measurement = obs_.measurement;
  evaluateEnergy(geometry_, out.pose, obs_, options_.cues, &out.energy);
  ++frame_;
  return out;
}

}  // namespace mmmsim::tracker

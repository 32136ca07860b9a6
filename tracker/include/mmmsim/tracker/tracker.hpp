#pragma once
// The markerless stereo tracker (SPEC §8): per stereo pair, image processing (gradient maps, skin
// blobs, stereo triangulation of head and hands), then an annealed particle filter over the
// 14-DoF hmc configuration whose estimate is the weighted mean of the particles. Optionally half of
// the particles are proposed by inverse kinematics from the measured hands and head. The first
// frame is searched from a standing-pose hypothesis built from the head and hand blobs.
// Deterministic for a seed (random numbers are drawn per particle from a counter-based generator,
// so the thread count does not change the result).
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include "mmmsim/tracker/cues.hpp"
#include "mmmsim/tracker/common_view.hpp"
#include "mmmsim/tracker/hand_tip.hpp"
#include "mmmsim/tracker/particle_filter.hpp"
#include "mmmsim/tracker/skin_colour_split.hpp"
#include "mmmsim/tracker/thread_pool.hpp"

namespace mmmsim::tracker {

/// Loss detection and recovery: the estimate counts as lost when its head is farther than
/// head_gap_m from every stereo skin blob in `frames` frames in a row (it sits on no skin); the
/// tracker then labels the blobs without prior, as on the first frame, and searches again from
/// them (standing hypothesis, IK on the measured hands), keeping the subject's height, sleeves and
/// skin colour. (The prior-free head itself is no test: a hand raised over the head becomes it.)
struct RecoveryOptions {
  bool enabled = true;
  double head_gap_m = 0.15;
  int frames = 3;
};

struct TrackerOptions {
  int particles = 600;
  int layers = 3;                  ///< annealing layers per frame (1 = a plain particle filter)
  double ess_fraction = 0.3;       ///< survival rate that sets each layer's annealing exponent
  /// Weigh and resample torso, left arm and right arm separately (partitioned sampling); false =
  /// one weight per particle from the total energy (the seed's filter).
  bool partitioned = true;
  double layer_noise_decay = 0.5;  ///< diffusion noise factor from one layer to the next
  bool ik_sampling = true;         ///< propose part of the particles by IK from the measured hands
  double ik_fraction = 0.5;
  double ik_target_sigma_m = 0.015;   ///< noise on the measured hand/head used as IK target
  double ik_swivel_sigma_rad = 0.25;  ///< swivel noise around the particle's own swivel
  /// A particle's hand (head) is re-solved only when its cue point is farther than this from the
  /// measurement (m): IK rescues lost parts and leaves well-placed ones to the cues.
  double ik_gate_m = 0.06;
  bool ik_in_layers = false;       ///< also propose by IK after the resampling of every layer
  /// The estimate is the weighted mean of the particles within this many diffusion σ (per DoF) of
  /// the heaviest one, per part; ≤ 0 = of all particles (the seed's weighted mean).
  double mode_radius_sigmas = 8.0;
  double velocity_gain = 0.8;      ///< prediction: q + gain·(last mean − the mean before)
  /// The same gain for an arm whose hand has no measurement in this frame (its blob was lost, or
  /// the hand left the view): nothing checks the extrapolation, and a constant velocity ran such
  /// an arm 0.8 m away within 8 frames.
  double unmeasured_velocity_gain = 0.0;
  /// Per-DoF diffusion noise σ of the first layer (m, rad); zero = the defaults.
  HmcState noise = HmcState::Zero();
  int threads = 2;
  /// Switch OpenCV's internal threading off (a process-wide setting; the tracker parallelises itself).
  bool opencv_single_thread = true;
  std::uint64_t seed = 1;
  /// Subject height (m); unset = estimated on the first frame from the head height above the floor.
  std::optional<double> height_m;
  /// Clothing: short sleeves make the forearms part of the hand blobs. Unset = decided on the
  /// first frame from the length of the hand blobs (hand alone ≈ 0.11 H, with the bare forearm
  /// ≈ 0.27 H).
  std::optional<bool> short_sleeves;
  /// Disparity noise of the blob centroids (px): the distance cue is that much softer along the
  /// viewing ray (0 = isotropic, as the seed).
  double disparity_sigma_px = 0.3;
  /// On the first frame, narrow the skin thresholds to the colour of the head blob.
  bool adapt_skin_colour = true;
  /// On the first frame, when the generic skin rule gives no head or no hand blob (skin-coloured
  /// clothing joins trunk, arms and head into one region), split its pixels into 2 and 3 colour
  /// clusters and use the cluster rule whose blobs give a head and most hands (skin_colour_split.hpp).
  bool split_skin_colour = true;
  /// Short sleeves: also measure each hand's distal end (hand_tip.hpp) and score and propose the
  /// arms with it, from the second frame on (the predicted elbow tells the ends apart).
  bool hand_tips = true;
  /// Crop blobs that a side border cuts in one image to the part both cameras see (common_view.hpp).
  bool common_view = true;
  /// Score a hand blob cut by a border against the model's skin in view (cut_planes.hpp).
  bool cut_hands = true;
  /// Diffusion factor of an arm whose hand is cut by a side border and whose far end is unmeasured.
  double cut_arm_noise_factor = 0.5;
  /// Diffusion factor of an arm whose hand has left the common view (Measurement::out_of_view):
  /// only the part of the arm in view is observed, and its depth hardly.
  double out_of_view_arm_noise_factor = 0.5;
  HandTipOptions hand_tip;
  int init_particles = 3000;
  int init_layers = 10;
  RecoveryOptions recovery;

  CueOptions cues;
  GradientOptions gradient;
  SkinOptions skin;
  StereoMatchOptions stereo;
  DisparityOptions disparity;
  LabelOptions labels;
};

/// The default per-DoF noise (m, rad).
HmcState defaultNoise();

/// Makes the hmc geometry of a subject of the given height.
using GeometryFactory = std::function<HmcGeometry(double height_m)>;

struct FrameResult {
  HmcState q;                  ///< the estimate in hmc terms (m, rad; base rotation in the world)
  HmcPose pose;                ///< its forward kinematics (world, m)
  Measurement measurement;     ///< the labelled head/hand measurement of this frame
  int blobs_left = 0, blobs_right = 0, stereo_blobs = 0;
  EnergyParts energy;          ///< cue values of the estimate
  double preprocess_ms = 0, filter_ms = 0;
  /// Distance between the model's head and the nearest stereo skin blob (m); −1 = no blob.
  double head_gap_m = -1;
  bool recovered = false;      ///< this frame re-initialised the estimate (RecoveryOptions)
};

class Tracker {
 public:
  Tracker(StereoRig rig, TrackerOptions options, GeometryFactory geometry = HmcGeometry::fromHeight);
  /// Neither copyable nor movable: the frame observation points at the tracker's own rig (a moved
  /// tracker would score against the moved-from one's). Hold it by unique_ptr to pass it on.
  Tracker(const Tracker&) = delete;
  Tracker& operator=(const Tracker&) = delete;
  Tracker(Tracker&&) = delete;
  Tracker& operator=(Tracker&&) = delete;

  /// Processes the next stereo pair (8-bit BGR, the calibration's image size).
  FrameResult track(const cv::Mat& left_bgr, const cv::Mat& right_bgr);

  /// Debugging only: start from a known configuration (hmc terms, m/rad) instead of the
  /// first-frame search. Call before the first track().
  void initialiseFrom(const HmcState& q, double height_m);

  bool initialised() const { return initialised_; }
  const HmcGeometry& geometry() const { return geometry_; }
  const StereoRig& rig() const { return rig_; }
  /// The options as used (normalised); the skin rule in use is skin().
  const TrackerOptions& options() const { return options_; }
  const SkinOptions& skin() const { return skin_; }
  int frameIndex() const { return frame_; }

 private:
  void preprocess(const cv::Mat& left, const cv::Mat& right, FrameResult& out);
  void labelMeasurement(const cv::Mat* const input[2], FrameResult& out);
  /// Segments both images with `skin`, matches, merges necks and labels without prior.
  void segmentAndLabelFirst(const cv::Mat* const input[2], const SkinOptions& skin);
  /// First frame: the colour-cluster rule instead of the generic one when that finds a better
  /// head-and-hands arrangement (split_skin_colour). Leaves blobs_, stereo_ and the measurement of
  /// the rule it keeps.
  void splitSkinColour(const cv::Mat* const input[2]);
  /// First frame: subject height and sleeves from the measurement (unless given), the standing
  /// hypothesis, the scattered particles, a wide annealing, down to the tracking particle count.
  void searchFirstFrame();
  /// The first frame's search from the measurement of this frame: scattered particles around the
  /// standing hypothesis, a wide annealing, down to the tracking particle count.
  void searchFromMeasurement();
  /// Distance from the estimate's head to the nearest stereo skin blob of this frame (m), −1
  /// without blobs: a model head that sits on no skin at all has lost the subject.
  double headGap() const;
  /// Re-initialises from `free` (the prior-free labelling of this frame), then anneals as a frame.
  void recover(const Measurement& free);
  /// Subject height (m) from the measured head's height above the floor, clamped to a human range.
  double estimateHeight(const Measurement& m) const;
  /// Mean length (m) of the measured hand blobs (not merged, not cut), none without one.
  std::optional<double> meanHandBlobLength(const Measurement& m) const;
  /// Short sleeves when the upper quartile of the per-frame mean hand-blob lengths exceeds the
  /// geometric mean of the hand-alone and hand-and-forearm skin lengths.
  bool sleevesLookShort(const std::vector<double>& lengths_m) const;
  /// Early frames: the height (unless TrackerOptions::height_m is given; upper quartile of the
  /// per-frame estimates) and the sleeves (unless short_sleeves is given) decided again from the
  /// frames so far, this frame's labelled measurement included.
  void reviewSubject();
  /// Upright, facing the left camera, head at the measured head: sets the reference yaw and
  /// returns the base configuration (arms hanging).
  HmcState standingHypothesis(const Measurement& m);
  /// The first particles: q0 with scattered base, arms solved for the measured hands (random
  /// swivel) or scattered around hanging.
  void scatterFirstParticles(const HmcState& q0, const Measurement& m);
  void predict();
  /// Re-solves the arms of q for the measured hands (and moves the base to the measured head),
  /// target and swivel noise scaled by `factor`.
  void proposeByIk(HmcState& q, CounterRng& rng, double factor) const;
  /// Energies of every particle (total and per part), in parallel.
  void evaluate(std::vector<HmcState>& particles);
  /// Annealing weights from the energies: per part (partitioned) or from the total.
  void weigh();
  /// Draws `count` particles: each part's DoF from its own weights (partitioned sampling).
  void resample(int count, std::uint64_t stream);
  /// Weighted mean of the dominant mode, per part with the part's weights (mode_radius_sigmas).
  HmcState estimate() const;
  /// `layers` annealing layers; layer l + 1 diffuses with noise_decay^(l + 1) of the noise.
  void anneal(int layers, std::uint64_t stream, double noise_decay);
  /// Adds noise σ·factor; with `ik`, the IK share of the particles is then re-solved by proposeByIk.
  void diffuse(std::vector<HmcState>& particles, double factor, std::uint64_t stream, bool ik) const;
  HmcState toHmc(const HmcState& internal) const;
  HmcState fromHmc(const HmcState& hmc) const;
  void setGeometry(double height_m);

  // Configuration: set at construction, never changed.
  StereoRig rig_;
  const TrackerOptions options_;  ///< as given, normalised (default noise, counts ≥ 1)
  GeometryFactory factory_;
  // State.
  /// The skin rule in use: options_.skin until the first frame narrows it to the subject's skin
  /// colour (adapt_skin_colour) or picks a colour-cluster rule (split_skin_colour).
  SkinOptions skin_;
  HmcGeometry geometry_;
  HmcState lower_, upper_;          ///< limits of the internal state
  Eigen::Matrix3d R_world_ref_ = Eigen::Matrix3d::Identity();  ///< reference yaw of the base angles
  bool initialised_ = false;
  int frame_ = 0;
  int lost_frames_ = 0;                   ///< frames in a row with the head gap over RecoveryOptions::head_gap_m
  std::vector<double> sleeve_lengths_m_;  ///< per-frame mean hand-blob lengths (reviewSubject)
  std::vector<double> head_heights_m_;    ///< per-frame height estimates from the head (reviewSubject)

  std::unique_ptr<ThreadPool> pool_;
  FrameObservation obs_;
  SkinScratch skin_scratch_[2];
  cv::Mat undistorted_[2];
  cv::Mat gray_[2];
  cv::Mat undistort_map_[2][2];
  std::vector<Blob> blobs_[2];
  std::vector<StereoBlob> stereo_;
  HmcPose predicted_pose_;  ///< forward kinematics of this frame's prediction (labelMeasurement)

  std::vector<HmcState> particles_, scratch_;
  std::array<std::vector<double>, kPartCount> part_energy_, part_weight_;
  std::vector<double> total_energy_;
  std::vector<int> indices_;
  HmcState mean_, previous_mean_;
  bool have_previous_mean_ = false;
  PerSide<double> held_depth_m_{};  ///< Measurement::held_depth_m, updated while the hand is measured
  HmcState last_output_;
};

}  // namespace mmmsim::tracker

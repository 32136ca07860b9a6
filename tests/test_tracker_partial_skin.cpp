// A hand blob that is only a piece of the skin (partial_skin.hpp): whole blobs keep the skin
// centroid; a piece is compared with the nearest admissible point of the skin interval, over random
// configurations; the distance cue of the true pose no longer pulls a side-on forearm whose hand
// alone was segmented.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/tracker/cues.hpp"
#include "mmmsim/tracker/partial_skin.hpp"

using namespace mmmsim::tracker;

namespace {

double cueMetric(const Eigen::Vector3d& model, const SkinBlobObservation& b) {
  return rayWeightedSquaredDistance(model - b.p_world_m, b.ray_world, b.var_m2, b.depth_var_m2);
}

struct RandomArm {
  HmcGeometry g = HmcGeometry::fromHeight(1.75);
  HmcPose pose;
  Eigen::Vector3d camera{0.0, 0.0, 1.2};
  std::mt19937 rng;
  explicit RandomArm(unsigned seed, bool short_sleeves) : rng(seed) {
    g.updateSkinCentroids(short_sleeves);
    std::uniform_real_distribution<double> u(0, 1);
    HmcState q = HmcState::Zero();
    q << 0.1, 2.4, 0.53 * 1.75, 0, 3.14159, 0, 0, 0, 0, 0, 0, 0, 0, 0;
    for (int d = kLSx; d < kHmcDof; ++d) q[d] = g.lower[d] + u(rng) * (g.upper[d] - g.lower[d]);
    forwardKinematics(g, q, pose);
  }
  Eigen::Vector3d axis(Side side) const { return pose.R(forearm(side)).col(2); }
  SkinBlobObservation blobAt(const Eigen::Vector3d& p, double length_m) const {
    SkinBlobObservation b;
    b.p_world_m = p;
    b.ray_world = (p - camera).normalized();
    b.p_world_camera_m = camera;
    b.length_m = length_m;
    b.var_m2 = 0.04 * 0.04;
    b.depth_var_m2 = 0.1 * 0.1;
    return b;
  }
};

}  // namespace

TEST(TrackerPartialSkin, AWholeBlobKeepsTheSkinCentroid) {
  for (unsigned seed = 0; seed < 200; ++seed) {
    const RandomArm arm(seed, seed % 2 == 0);
    for (Side side : kSides) {
      const double whole = projectedSkinLength(arm.g, arm.pose, side, arm.camera);
      ASSERT_GT(whole, 0.0);
      ASSERT_LE(whole, arm.g.skin_hi_m - arm.g.skin_lo_m + 1e-12);
      const SkinBlobObservation b = arm.blobAt(arm.pose.p_world_hand_cue_m[side], 0.5 * whole + 1e-6);
      EXPECT_FALSE(partialSkinPoint(arm.g, arm.pose, side, b, PartialSkinOptions{}).has_value()) << seed;
    }
  }
}

TEST(TrackerPartialSkin, APieceIsComparedWithTheNearestAdmissiblePointOfTheSkin) {
  std::mt19937 noise(7);
  std::normal_distribution<double> n(0, 0.1);
  int pieces = 0;
  for (unsigned seed = 0; seed < 300; ++seed) {
    const RandomArm arm(seed, seed % 2 == 1);
    const Side side = kSides[seed % 2];
    const double whole = projectedSkinLength(arm.g, arm.pose, side, arm.camera);
    const double length = 0.3 * whole;
    const Eigen::Vector3d measured = arm.pose.p_world_hand_cue_m[side] + Eigen::Vector3d(n(noise), n(noise), n(noise));
    const SkinBlobObservation b = arm.blobAt(measured, length);
    const PartialSkinOptions o;
    const std::optional<double> z = partialSkinPoint(arm.g, arm.pose, side, b, o);
    ASSERT_TRUE(z.has_value()) << seed;
    ++pieces;
    // Within the interval shrunk by half the piece's length along the axis …
    const double sin_axis = std::sqrt(std::max(0.0, 1.0 - std::pow(arm.axis(side).dot(b.ray_world), 2)));
    const double half = std::min(0.5 * length / std::max(sin_axis, o.min_sin), 0.5 * (arm.g.skin_hi_m - arm.g.skin_lo_m));
    const double lo = arm.g.skin_lo_m + half, hi = arm.g.skin_hi_m - half;
    EXPECT_GE(*z, lo - 1e-12);
    EXPECT_LE(*z, hi + 1e-12);
    // … and no point of it is nearer in the cue's metric (dense search).
    const Eigen::Vector3d& elbow = arm.pose.p_world_elbow_m[side];
    const double best = cueMetric(elbow + *z * arm.axis(side), b);
    for (int k = 0; k <= 1000; ++k) {
      const double zk = lo + (hi - lo) * k / 1000.0;
      ASSERT_LE(best, cueMetric(elbow + zk * arm.axis(side), b) + 1e-9) << seed << " z " << *z << " zk " << zk;
    }
  }
  EXPECT_EQ(pieces, 300);
}

TEST(TrackerPartialSkin, OffSwitchesItOff) {
  const RandomArm arm(3, true);
  PartialSkinOptions o;
  o.enabled = false;
  EXPECT_FALSE(partialSkinPoint(arm.g, arm.pose, Side::Left, arm.blobAt(arm.pose.p_world_hand_m[Side::Left], 0.01), o).has_value());
}

TEST(TrackerPartialSkin, TheTruePoseIsNotPulledByAHandAloneOfABareForearm) {
  // Short sleeves, left forearm held sideways (across the viewing ray): only the hand was segmented,
  // so the blob is short and sits at the hand, 0.1 m or more from the skin centroid mid-forearm.
  HmcGeometry g = HmcGeometry::fromHeight(1.75);
  g.updateSkinCentroids(true);
  HmcState q = HmcState::Zero();
  q << 0.0, 2.4, 0.53 * 1.75, 0, 3.14159, 0, 0, 0, 1.4, 0.0, 0, 0, 0, 0;
  HmcPose pose;
  forwardKinematics(g, q, pose);
  Eigen::Matrix3d R_world_cam;
  R_world_cam.col(0) = Eigen::Vector3d(1, 0, 0);
  R_world_cam.col(1) = Eigen::Vector3d(0, 0, -1);
  R_world_cam.col(2) = Eigen::Vector3d(0, 1, 0);
  FrameObservation frame;
  const StereoRig rig = makeIdealRig(640, 480, 533, 0.093, R_world_cam, Eigen::Vector3d(0, 0, 1.2));
  frame.rig = &rig;
  Measurement& m = frame.measurement;
  m.valid[kLeftHand] = true;
  m.p_world_m[kLeftHand] = pose.p_world_hand_m[0];
  m.length_m[kLeftHand] = 0.08;  // a hand, not hand and forearm (≈ 0.45 m)
  m.ray_world[kLeftHand] = (pose.p_world_hand_m[0] - rig.camera[0].p_world_centre_m).normalized();
  m.depth_sigma_m[kLeftHand] = 0.1;
  ASSERT_GT((pose.p_world_hand_cue_m[0] - pose.p_world_hand_m[0]).norm(), 0.1);
  CueOptions o;
  o.gradient = false;
  o.upright_sigma_rad = 0;
  EnergyParts with, without;
  evaluateEnergy(g, pose, frame, o, &with);
  o.partial_skin.enabled = false;
  evaluateEnergy(g, pose, frame, o, &without);
  EXPECT_LT(with.part[kPartLeftArm], 0.5);      // within a fraction of σ_d
  EXPECT_GT(without.part[kPartLeftArm], 5.0);   // the centroid rule: > 2 σ_d off
}

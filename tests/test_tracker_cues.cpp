// Image cues on synthetic stereo views of the hmc model: skin blobs are found, matched and
// triangulated near the model's skin centroids and labelled by side; the gradient cue prefers the
// true pose; the neck merge; the depth-aware distance cue.
#include <gtest/gtest.h>

#include "mmmsim/tracker/cues.hpp"
#include "mmmsim/tracker/measurement.hpp"
#include "mmmsim/tracker/synthetic_view.hpp"

using namespace mmmsim::tracker;

namespace {

struct Scene {
  HmcGeometry g = HmcGeometry::fromHeight(1.75);
  StereoRig rig;
  HmcState q = HmcState::Zero();
  HmcPose pose;
  cv::Mat left, right;

  explicit Scene(bool short_sleeves = false) {
    Eigen::Matrix3d R_world_cam;
    R_world_cam.col(0) = Eigen::Vector3d(1, 0, 0);
    R_world_cam.col(1) = Eigen::Vector3d(0, 0, -1);
    R_world_cam.col(2) = Eigen::Vector3d(0, 1, 0);
    rig = makeIdealRig(640, 480, 533, 0.093, R_world_cam, Eigen::Vector3d(0, 0, 1.2));
    // Facing the cameras 2.3 m away; right arm raised sideways, left forearm forward.
    q << 0.05, 2.3, 0.53 * 1.75, 0, 3.14159, 0, 0.6, 0.0, 0.3, 1.2, 0.2, 0.0, -1.3, 0.5;
    g.updateSkinCentroids(short_sleeves);
    forwardKinematics(g, q, pose);
    SyntheticAppearance a;
    a.short_sleeves = short_sleeves;
    left = drawSyntheticView(g, pose, rig.camera[0], a);
    a.noise_seed = 2;
    right = drawSyntheticView(g, pose, rig.camera[1], a);
  }
};

}  // namespace

TEST(TrackerCues, SkinBlobsAreTriangulatedAtTheSkinCentroidsAndLabelledBySide) {
  for (bool short_sleeves : {false, true}) {
    Scene s(short_sleeves);
    SkinScratch scratch;
    const std::vector<Blob> bl = findSkinBlobs(s.left, SkinOptions{}, scratch);
    const std::vector<Blob> br = findSkinBlobs(s.right, SkinOptions{}, scratch);
    ASSERT_EQ(bl.size(), 3u) << short_sleeves;
    ASSERT_EQ(br.size(), 3u);
    std::vector<StereoBlob> sb = matchStereoBlobs(s.rig, bl, br, StereoMatchOptions{});
    ASSERT_EQ(sb.size(), 3u);
    const Measurement m = labelWithoutPrior(sb, s.rig, LabelOptions{});
    ASSERT_EQ(m.count(), 3);
    const auto model = entityPoints(s.pose);
    for (int e = 0; e < kEntityCount; ++e)
      EXPECT_LT((m.p_world_m[e] - model[e]).norm(), 0.03) << "entity " << e << " short sleeves " << short_sleeves;
    // Relabelling with the prediction swapped keeps following the prediction.
    const Measurement swapped = labelWithPrior(sb, {model[0], model[2], model[1]}, LabelOptions{});
    EXPECT_LT((swapped.p_world_m[kLeftHand] - model[kRightHand]).norm(), 0.03);
  }
}

TEST(TrackerCues, GradientCuePrefersTheTruePose) {
  Scene s;
  FrameObservation obs;
  obs.rig = &s.rig;
  obs.gradient[0].compute(s.left, GradientOptions{});
  obs.gradient[1].compute(s.right, GradientOptions{});
  CueOptions o;
  o.distance = false;
  o.upright_sigma_rad = 0;
  EnergyParts truth;
  evaluateEnergy(s.g, s.pose, obs, o, &truth);
  EXPECT_LT(truth.gradient, 0.35);
  EXPECT_GT(truth.contour_points, 200);
  for (int d = 0; d < kHmcDof; ++d) {
    HmcState q = s.q;
    q[d] += d < 3 ? 0.04 : 0.15;
    HmcPose pose;
    forwardKinematics(s.g, q, pose);
    EnergyParts moved;
    evaluateEnergy(s.g, pose, obs, o, &moved);
    EXPECT_GT(moved.total, truth.total) << "DoF " << d;
  }
}

TEST(TrackerCues, DistanceCueIsSofterAlongTheViewingRay) {
  Scene s;
  FrameObservation obs;
  obs.rig = &s.rig;
  CueOptions o;
  o.gradient = false;
  o.upright_sigma_rad = 0;
  const auto model = entityPoints(s.pose);
  obs.measurement.valid = {true, false, false};
  obs.measurement.p_world_m[kHead] = model[kHead];
  setDepthUncertainty(obs.measurement, s.rig, 0.3);
  EXPECT_GT(obs.measurement.depth_sigma_m[kHead], 0.01);
  // Moving the model 3 cm sideways costs more than 3 cm along the ray.
  auto energyWithHeadAt = [&](const Eigen::Vector3d& offset) {
    obs.measurement.p_world_m[kHead] = model[kHead] + offset;
    return evaluateEnergy(s.g, s.pose, obs, o);
  };
  const Eigen::Vector3d ray = obs.measurement.ray_world[kHead];
  const double across = energyWithHeadAt(0.03 * ray.cross(Eigen::Vector3d::UnitZ()).normalized());
  const double along = energyWithHeadAt(0.03 * ray);
  EXPECT_NEAR(across, 0.03 * 0.03 / (o.distance_sigma_m * o.distance_sigma_m), 1e-9);
  const double sz = obs.measurement.depth_sigma_m[kHead];
  EXPECT_NEAR(along, 0.03 * 0.03 / (o.distance_sigma_m * o.distance_sigma_m + sz * sz), 1e-9);
  EXPECT_LT(along, 0.7 * across);
  EXPECT_EQ(energyWithHeadAt(Eigen::Vector3d::Zero()), 0.0);
}

TEST(TrackerCues, NeckBelowAHeadIsMerged) {
  Scene s;
  auto blobAt = [&](const Eigen::Vector3d& p, double area) {
    StereoBlob b;
    b.left.centroid_px = s.rig.camera[0].project(p);
    b.right.centroid_px = s.rig.camera[1].project(p);
    b.disparity_px = b.left.centroid_px.x() - b.right.centroid_px.x();
    b.left.area_px = b.right.area_px = area;
    b.p_world_m = p;
    b.size_m = 2.0 * std::sqrt(area / 3.14159) * 2.3 / 533.0;
    return b;
  };
  std::vector<StereoBlob> blobs = {blobAt({0, 2.3, 1.6}, 2000), blobAt({0, 2.3, 1.47}, 300), blobAt({0.3, 2.3, 1.0}, 400)};
  mergeNecks(blobs, s.rig, 0.14);
  ASSERT_EQ(blobs.size(), 2u);
  EXPECT_NEAR(blobs[0].p_world_m.z(), (2000 * 1.6 + 300 * 1.47) / 2300.0, 0.005);
  EXPECT_NEAR(blobs[1].p_world_m.x(), 0.3, 1e-9);
}

TEST(TrackerCues, LostHandIsReacquiredWithinReach) {
  auto blobAt = [](const Eigen::Vector3d& p, double size_m) {
    StereoBlob b;
    b.p_world_m = p;
    b.size_m = size_m;
    return b;
  };
  // Head at 1.6 m; the right hand's blob is 0.5 m from its (lagging) prediction, beyond the gate.
  const std::vector<StereoBlob> blobs = {blobAt({0, 2.3, 1.6}, 0.2), blobAt({0.6, 2.3, 1.4}, 0.1), blobAt({-0.2, 2.3, 0.9}, 0.1)};
  const std::array<Eigen::Vector3d, kEntityCount> predicted = {Eigen::Vector3d(0, 2.3, 1.6), Eigen::Vector3d(-0.2, 2.3, 0.9),
                                                                Eigen::Vector3d(0.2, 2.3, 0.95)};
  LabelOptions o;
  const Measurement gated = labelWithPrior(blobs, predicted, o);
  EXPECT_TRUE(gated.valid[kHead]);
  EXPECT_TRUE(gated.valid[kLeftHand]);
  EXPECT_FALSE(gated.valid[kRightHand]);
  ArmReach reach;
  reach.p_world_shoulder_m = {Eigen::Vector3d(-0.19, 2.3, 1.45), Eigen::Vector3d(0.19, 2.3, 1.45)};
  reach.right_world = Eigen::Vector3d::UnitX();
  reach.reach_m = 0.6;
  const Measurement m = labelWithPrior(blobs, predicted, o, reach);
  ASSERT_TRUE(m.valid[kRightHand]);
  EXPECT_EQ(m.blob[kRightHand], 1);
  EXPECT_EQ(m.blob[kLeftHand], 2);
  // Out of reach: not taken.
  reach.reach_m = 0.2;
  EXPECT_FALSE(labelWithPrior(blobs, predicted, o, reach).valid[kRightHand]);
}

// Image cues on synthetic stereo views of the hmc model: skin blobs are found, matched and
// triangulated near the model's skin centroids and labelled by side; the gradient cue prefers the
// true pose; the neck merge; the depth-aware distance cue; the forearm ends of short sleeves; the
// colour-cluster split of a skin-coloured shirt; blobs cut by the image border; a hand that has
// left the view.
#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

#include "mmmsim/tracker/common_view.hpp"
#include "mmmsim/tracker/cues.hpp"
#include "mmmsim/tracker/cut_planes.hpp"
#include "mmmsim/tracker/hand_tip.hpp"
#include "mmmsim/tracker/skin_colour_split.hpp"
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

// The distance cue alone (no edges, no upright prior).
CueOptions distanceCueOnly() {
  CueOptions o;
  o.gradient = false;
  o.upright_sigma_rad = 0;
  return o;
}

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
  const CueOptions o = distanceCueOnly();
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

TEST(TrackerCues, ForearmEndsOfShortSleevesAreTriangulatedAtTheirModelPoints) {
  Scene s(true);
  SkinScratch scratch_left, scratch_right;
  const std::vector<Blob> bl = findSkinBlobs(s.left, SkinOptions{}, scratch_left);
  const std::vector<Blob> br = findSkinBlobs(s.right, SkinOptions{}, scratch_right);
  const std::vector<StereoBlob> sb = matchStereoBlobs(s.rig, bl, br, StereoMatchOptions{});
  const Measurement m = labelWithoutPrior(sb, s.rig, LabelOptions{});
  ASSERT_EQ(m.count(), 3);
  // The raised right arm is seen side-on: both ends are measured, near the model's tip and elbow-end points.
  const ForearmEnds right = measureForearmEnds(s.rig, sb[static_cast<size_t>(m.blob[kRightHand])], scratch_left.labels,
                                               scratch_right.labels, s.pose.p_world_elbow_m[1], HandTipOptions{});
  ASSERT_TRUE(right.distal);
  ASSERT_TRUE(right.proximal);
  EXPECT_LT((right.p_world_distal_m - s.pose.p_world_hand_tip_cue_m[1]).norm(), 0.04);
  EXPECT_LT((right.p_world_proximal_m - s.pose.p_world_elbow_cue_m[1]).norm(), 0.04);
  // The two model points are a forearm apart, so the test above tells the ends apart.
  EXPECT_GT((s.pose.p_world_hand_tip_cue_m[1] - s.pose.p_world_elbow_cue_m[1]).norm(), 0.15);
  // With the elbow predicted at the hand, the ends swap.
  const ForearmEnds swapped = measureForearmEnds(s.rig, sb[static_cast<size_t>(m.blob[kRightHand])], scratch_left.labels,
                                                 scratch_right.labels, s.pose.p_world_hand_m[1], HandTipOptions{});
  ASSERT_TRUE(swapped.proximal);
  EXPECT_GT((swapped.p_world_proximal_m - s.pose.p_world_elbow_cue_m[1]).norm(), 0.15);
  EXPECT_LT((swapped.p_world_proximal_m - s.pose.p_world_hand_tip_cue_m[1]).norm(), 0.08);
}

TEST(TrackerCues, ForearmEndAtTheImageBorderIsNotUsed) {
  cv::Mat labels(100, 200, CV_32S, cv::Scalar(0));
  cv::rectangle(labels, cv::Point(100, 45), cv::Point(199, 54), cv::Scalar(1), cv::FILLED);  // a bar up to the right border
  cv::Mat mask;
  labels.convertTo(mask, CV_8U, 255);
  Blob b;
  b.label = 1;
  b.box = cv::Rect(100, 45, 100, 10);
  b.area_px = 1000;
  b.centroid_px = {149.5, 49.5};
  b.length_px = 100;
  b.width_px = 10;
  b.axis_px = {1, 0};
  const ForearmEndsPx ends = forearmEndsPx(b, labels, {90, 50}, HandTipOptions{});
  EXPECT_TRUE(ends.proximal);
  EXPECT_NEAR(ends.p_proximal_px.x(), 104.5, 0.6);  // the first bar width from the elbow side
  EXPECT_FALSE(ends.distal);                         // the far end touches the border
  const ForearmEndsPx inside = forearmEndsPx(b, labels, {300, 50}, HandTipOptions{});  // elbow on the border side
  EXPECT_FALSE(inside.proximal);
  EXPECT_FALSE(inside.distal);
}

TEST(TrackerCues, SkinColouredShirtIsSplitOffByColourClusters) {
  // A skin-coloured disc (the head) on a more saturated "shirt" of the same hue: the generic rule
  // takes both as one region; the cluster rule of the disc's colour takes the disc alone.
  cv::Mat hsv(200, 200, CV_8UC3, cv::Scalar(100, 20, 150));  // greyish background
  cv::rectangle(hsv, cv::Point(50, 80), cv::Point(150, 199), cv::Scalar(13, 152, 115), cv::FILLED);
  cv::circle(hsv, cv::Point(100, 50), 30, cv::Scalar(12, 110, 190), cv::FILLED);
  cv::Mat bgr;
  cv::cvtColor(hsv, bgr, cv::COLOR_HSV2BGR);
  SkinScratch scratch;
  const SkinOptions generic;
  const std::vector<Blob> all = findSkinBlobs(bgr, generic, scratch);
  ASSERT_EQ(all.size(), 1u);
  const std::vector<ColourCluster> clusters = skinColourClusters(scratch.hsv, scratch.mask, 2);
  ASSERT_EQ(clusters.size(), 2u);
  const int disc = clusters[0].mean_sat < clusters[1].mean_sat ? 0 : 1;
  EXPECT_NEAR(clusters[static_cast<size_t>(disc)].mean_sat, 110, 4);
  EXPECT_NEAR(clusters[static_cast<size_t>(1 - disc)].mean_sat, 152, 4);
  const SkinOptions narrowed = clusterSkinOptions(generic, clusters, disc);
  EXPECT_LT(narrowed.sat_high, 152);
  const std::vector<Blob> head = findSkinBlobs(bgr, narrowed, scratch);
  ASSERT_EQ(head.size(), 1u);
  EXPECT_NEAR(head[0].area_px, 3.14159 * 30 * 30, 150);
  EXPECT_NEAR(head[0].centroid_px.y(), 50, 1.5);
}

TEST(TrackerCues, BlobCutByTheBorderIsCroppedToTheCommonView) {
  Scene s;
  const int W = 640;
  cv::Mat labels_left(480, W, CV_32S, cv::Scalar(0)), labels_right(480, W, CV_32S, cv::Scalar(0));
  // An object over columns 570…669 in the left image (cut at 639), 30 px of disparity: 540…639 in
  // the right image, i.e. seen whole there.
  cv::rectangle(labels_left, cv::Point(570, 100), cv::Point(W - 1, 120), cv::Scalar(1), cv::FILLED);
  cv::rectangle(labels_right, cv::Point(540, 100), cv::Point(W - 1 - 2, 120), cv::Scalar(1), cv::FILLED);
  auto blobOf = [](const cv::Mat& labels) {
    Blob b;
    b.label = 1;
    b.box = cv::boundingRect(labels == 1);
    EXPECT_TRUE(remeasureBlobShape(b, labels));
    return b;
  };
  std::vector<Blob> left{blobOf(labels_left)}, right{blobOf(labels_right)};
  EXPECT_NEAR(left[0].area_px / right[0].area_px, 70.0 / 98.0, 1e-9);
  cropToCommonView(s.rig, left, right, labels_left, labels_right);
  EXPECT_TRUE(left[0].cut);
  ASSERT_TRUE(right[0].cut);
  EXPECT_EQ(right[0].view_x_hi, W - 1 - 30);
  EXPECT_EQ(right[0].box.x + right[0].box.width - 1, W - 1 - 30);
  EXPECT_DOUBLE_EQ(right[0].area_px, left[0].area_px);
  EXPECT_NEAR(left[0].centroid_px.x() - right[0].centroid_px.x(), 30.0, 1e-9);
}

TEST(TrackerCues, CutHandIsComparedWithTheModelSkinInView) {
  HmcGeometry g = HmcGeometry::fromHeight(1.75);
  g.updateSkinCentroids(false);
  HmcPose pose;
  forwardKinematics(g, HmcState::Zero(), pose);  // arms hanging: the forearm axis is world z
  const Eigen::Vector3d dir = pose.R(forearm(Side::Left)).col(2);
  EXPECT_TRUE(visibleSkinOffset(g, pose, Side::Left, nullptr, 0).isZero());
  // A plane across the forearm halfway along the hand's skin, keeping the part nearer the elbow.
  const double mid = 0.5 * (g.skin_lo_m + g.skin_hi_m);
  const Eigen::Vector3d p_cut = pose.p_world_elbow_m[Side::Left] + mid * dir;
  Eigen::Vector4d plane;
  plane << dir, -dir.dot(p_cut);  // n·p + c ≥ 0 on the elbow side (z > mid)
  const Eigen::Vector3d offset = visibleSkinOffset(g, pose, Side::Left, &plane, 1);
  EXPECT_NEAR(offset.dot(dir), 0.5 * (mid + g.skin_hi_m) - mid, 1e-9);
  EXPECT_NEAR((offset - offset.dot(dir) * dir).norm(), 0.0, 1e-12);
  // The border planes of a blob at the right border of an image keep the image side.
  Scene s;
  Blob b;
  b.box = cv::Rect(600, 100, 40, 20);
  std::array<Eigen::Vector4d, 8> planes{};
  ASSERT_EQ(appendCutPlanes(b, s.rig.camera[0], 2, planes, 0), 1);
  const Eigen::Vector3d inside = s.rig.camera[0].p_world_centre_m + 2.0 * s.rig.camera[0].rayWorld({500, 110});
  const Eigen::Vector3d outside = s.rig.camera[0].p_world_centre_m + 2.0 * s.rig.camera[0].rayWorld({700, 110});
  EXPECT_GT(planes[0].head<3>().dot(inside) + planes[0][3], 0);
  EXPECT_LT(planes[0].head<3>().dot(outside) + planes[0][3], 0);
}

TEST(TrackerCues, HandThatLeftTheViewIsKeptOutsideAndAtItsHeldDepth) {
  Scene s;
  FrameObservation obs;
  obs.rig = &s.rig;
  const CueOptions o = distanceCueOnly();
  HmcPose pose = s.pose;
  const PinholeCamera& cam = s.rig.camera[0];
  const double held = cam.R_cam_world.row(2).dot(pose.p_world_hand_m[1] - pose.p_world_shoulder_m[1]);
  auto rightArm = [&](bool flagged) {
    obs.measurement = Measurement{};
    obs.measurement.out_of_view[1] = flagged;
    obs.measurement.held_depth_m[1] = held;
    EnergyParts parts;
    evaluateEnergy(s.g, pose, obs, o, &parts);
    return parts.part[kPartRightArm];
  };
  // The hand in view (the synthetic pose): a cost only when the hand is flagged as out of view.
  ASSERT_TRUE(cam.inImage(cam.project(pose.p_world_hand_m[1])));
  EXPECT_EQ(rightArm(false), 0.0);
  const double in_view = rightArm(true);
  EXPECT_GT(in_view, 1.0);
  // Moved beyond the left image border at the same depth: no cost.
  const Eigen::Vector3d p_cam = cam.R_cam_world * pose.p_world_hand_m[1] + cam.t_cam_world_m;
  const double x_out = (-20 - cam.cx) * p_cam.z() / cam.fx;  // 20 px left of the image
  const Eigen::Vector3d shift_world = cam.R_cam_world.transpose() * Eigen::Vector3d(x_out - p_cam.x(), 0, 0);
  pose.p_world_hand_m[1] += shift_world;
  EXPECT_NEAR(rightArm(true), 0.0, 1e-12);
  // Out of view but 0.1 m nearer the camera than held: the depth hold, (0.1/σ)².
  pose.p_world_hand_m[1] -= 0.1 * cam.R_cam_world.row(2).transpose();
  EXPECT_NEAR(rightArm(true), 0.01 / (o.out_of_view_depth_sigma_m * o.out_of_view_depth_sigma_m), 1e-9);
}

// The tracker object: it is neither copyable nor movable (its frame observation points at its own
// rig), and tracking leaves its options as given (the skin rule the first frame adapts is state).
#include <gtest/gtest.h>

#include <type_traits>

#include "mmmsim/tracker/synthetic_view.hpp"
#include "mmmsim/tracker/tracker.hpp"

using namespace mmmsim::tracker;

static_assert(!std::is_copy_constructible_v<Tracker> && !std::is_copy_assignable_v<Tracker>);
static_assert(!std::is_move_constructible_v<Tracker> && !std::is_move_assignable_v<Tracker>);

TEST(TrackerTracker, TrackingLeavesTheOptionsAsGiven) {
  Eigen::Matrix3d R_world_cam;
  R_world_cam.col(0) = Eigen::Vector3d(1, 0, 0);
  R_world_cam.col(1) = Eigen::Vector3d(0, 0, -1);
  R_world_cam.col(2) = Eigen::Vector3d(0, 1, 0);
  const StereoRig rig = makeIdealRig(640, 480, 533, 0.093, R_world_cam, Eigen::Vector3d(0, 0, 1.2));
  const HmcGeometry g = HmcGeometry::fromHeight(1.75);
  HmcState q;
  q << 0.05, 2.3, 0.53 * 1.75, 0, 3.14159, 0, 0.6, 0.0, 0.3, 1.2, 0.2, 0.0, -1.3, 0.5;
  HmcPose pose;
  forwardKinematics(g, q, pose);
  SyntheticAppearance a;
  const cv::Mat left = drawSyntheticView(g, pose, rig.camera[0], a);
  a.noise_seed = 2;
  const cv::Mat right = drawSyntheticView(g, pose, rig.camera[1], a);

  TrackerOptions o;
  o.particles = 60;
  o.init_particles = 120;
  o.init_layers = 3;
  o.layer_noise_decay = 0.37;
  o.skin.hue_high = 25;
  o.skin.sat_low = 30;
  Tracker tracker(rig, o);
  for (int frame = 0; frame < 2; ++frame) {
    const FrameResult r = tracker.track(left, right);
    EXPECT_TRUE(r.measurement.valid[kHead]) << frame;
  }
  EXPECT_EQ(tracker.options().layer_noise_decay, 0.37);
  EXPECT_EQ(tracker.options().skin.hue_high, 25);
  EXPECT_EQ(tracker.options().skin.sat_low, 30);
  // The skin rule in use was narrowed to the head blob's colour (adapt_skin_colour).
  const SkinOptions& used = tracker.skin();
  EXPECT_TRUE(used.hue_high != 25 || used.sat_low != 30 || used.hue_low != o.skin.hue_low || used.sat_high != o.skin.sat_high);
}

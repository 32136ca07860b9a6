// The tracker's own fixed-size hmc forward kinematics agrees with MuJoCo on the models library's
// hmc model (the tracker's base sits 0.1 H below the models' torso frame, see hmc_from_models.hpp).
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/sim/qpos_map.hpp"
#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/hmc_from_models.hpp"

using namespace mmmsim;
using namespace mmmsim::tracker;

namespace {
models::HmcParams hmcParams(double height_m) {
  models::HmcParams p;
  p.height_m = height_m;
  p.mass_kg = 70;
  return p;
}
}  // namespace

TEST(TrackerHmcBody, ForwardKinematicsAgreesWithMujoco) {
  const double H = 1.83;
  const models::ModelDescription desc = models::buildHmc(hmcParams(H));
  const HmcGeometry g = hmcGeometryFromDescription(desc, H, Appearance::Model);
  const sim::Model model = sim::Model::fromDescription(desc);
  sim::Data data(model);
  const sim::QposMap map(hmcLayout(), model);
  const int s_head = model.requireSite("score_Head");
  const PerSide<int> s_shoulder{model.requireSite("score_LS"), model.requireSite("score_RS")};
  const PerSide<int> s_elbow{model.requireSite("score_LE"), model.requireSite("score_RE")};
  const PerSide<int> s_wrist{model.requireSite("score_LW"), model.requireSite("score_RW")};
  const PerSide<int> s_hand{model.requireSite("score_LHand"), model.requireSite("score_RHand")};
  auto site = [&](int id) { return Eigen::Vector3d(data->site_xpos[3 * id], data->site_xpos[3 * id + 1], data->site_xpos[3 * id + 2]); };

  std::mt19937_64 rng(11);
  Eigen::VectorXd qpos = Eigen::VectorXd::Zero(model.nq());
  for (int trial = 0; trial < 200; ++trial) {
    HmcState q;
    for (int d = 0; d < kHmcDof; ++d) q[d] = std::uniform_real_distribution<double>(g.lower[d] * 0.1, g.upper[d] * 0.1)(rng);
    for (int d = kBTx; d < kHmcDof; ++d) q[d] = std::uniform_real_distribution<double>(g.lower[d], g.upper[d])(rng);
    HmcPose pose;
    forwardKinematics(g, q, pose);
    // The models' torso frame is 0.1 H up the torso axis from the tracker's base.
    HmcState q_models = q;
    q_models.head<3>() += modelsTorsoOffset(H) * pose.R(Segment::Torso).col(2);
    map.toQpos(toHmcFileVector(q_models), qpos);
    data.setQpos(qpos.data());
    EXPECT_LT((site(s_head) - pose.p_world_head_m).norm(), 1e-9) << trial;
    for (Side side : kSides) {
      EXPECT_LT((site(s_shoulder[side]) - pose.p_world_shoulder_m[side]).norm(), 1e-9) << trial;
      EXPECT_LT((site(s_elbow[side]) - pose.p_world_elbow_m[side]).norm(), 1e-9) << trial;
      EXPECT_LT((site(s_wrist[side]) - pose.p_world_wrist_m[side]).norm(), 1e-9) << trial;
      EXPECT_LT((site(s_hand[side]) - pose.p_world_hand_m[side]).norm(), 1e-9) << trial;
    }
    // Every primitive sits where MuJoCo puts its geom (same order: bodies depth-first).
    ASSERT_EQ(static_cast<int>(g.primitives.size()), model->ngeom);
    for (int k = 0; k < model->ngeom; ++k) {
      const Primitive& p = g.primitives[static_cast<size_t>(k)];
      const int seg = static_cast<int>(p.segment);
      const Eigen::Vector3d centre = pose.R_world_segment[seg] * (0.5 * (p.p0_seg_m + p.p1_seg_m)) + pose.p_world_segment_m[seg];
      const Eigen::Vector3d mj(data->geom_xpos[3 * k], data->geom_xpos[3 * k + 1], data->geom_xpos[3 * k + 2]);
      EXPECT_LT((centre - mj).norm(), 1e-9) << "geom " << k << " trial " << trial;
      EXPECT_NEAR(p.r0_m, model->geom_size[3 * k], 1e-12);
    }
  }
}

TEST(TrackerHmcBody, ScaledGeometryEqualsTheModelOfThatHeight) {
  const HmcGeometry direct = hmcGeometryFromDescription(models::buildHmc(hmcParams(1.62)), 1.62);
  const HmcGeometry scaled = hmcGeometryFromModels(1.62);
  ASSERT_EQ(direct.primitives.size(), scaled.primitives.size());
  HmcState q = HmcState::Zero();
  q << 0.1, 2.0, 0.9, 0.1, 3.0, -0.1, 0.4, 0.2, 1.0, 1.2, 0.3, -0.2, -0.8, 0.7;
  HmcPose a, b;
  forwardKinematics(direct, q, a);
  forwardKinematics(scaled, q, b);
  EXPECT_LT((a.p_world_head_m - b.p_world_head_m).norm(), 1e-12);
  for (Side side : kSides) EXPECT_LT((a.p_world_hand_m[side] - b.p_world_hand_m[side]).norm(), 1e-12);
  for (size_t k = 0; k < direct.primitives.size(); ++k) {
    EXPECT_LT((direct.primitives[k].p0_seg_m - scaled.primitives[k].p0_seg_m).norm(), 1e-12);
    EXPECT_NEAR(direct.primitives[k].r1_m, scaled.primitives[k].r1_m, 1e-12);
  }
  EXPECT_EQ(direct.lower, scaled.lower);
}

TEST(TrackerHmcBody, GeometryFromModelsHasAllParts) {
  const HmcGeometry g = hmcGeometryFromModels(1.75);
  int per_segment[kSegmentCount] = {};
  for (const Primitive& p : g.primitives) ++per_segment[static_cast<int>(p.segment)];
  for (int s = 0; s < kSegmentCount; ++s) EXPECT_GT(per_segment[s], 0) << "segment " << s;
  EXPECT_NEAR(g.upper_arm_m, 0.188 * 1.75, 1e-12);
  EXPECT_NEAR(g.forearm_m, 0.145 * 1.75, 1e-12);
  EXPECT_NEAR(g.p_torso_shoulder_m[0].x(), -0.110 * 1.75, 1e-12);
  EXPECT_NEAR(g.p_torso_shoulder_m[1].z(), 0.288 * 1.75, 1e-12);
  EXPECT_LT(g.lower[kLEx], g.upper[kLEx]);
  EXPECT_NEAR(g.upper[kLSx], 190.0 * M_PI / 180.0, 1e-9);
}

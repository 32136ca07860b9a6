// HMC model: 14 DoF in the hmc layout, primitive shapes sized from H.
#include <gtest/gtest.h>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/sim/qpos_map.hpp"

using namespace mmmsim;

TEST(Hmc, FourteenDofNamedAsTheHmcLayoutInQposOrder) {
  const models::ModelDescription d = models::buildHmc();
  ASSERT_EQ(d.dof(), 14);
  EXPECT_EQ(d.jointNames(), hmcLayout()->componentNames());
  const sim::Model m = sim::Model::fromDescription(d);
  const sim::QposMap map(hmcLayout(), m);
  for (int i = 0; i < 14; ++i) EXPECT_EQ(map.qposAddress(i), i);
}

TEST(Hmc, ShapesScaleWithHeight) {
  for (double H : {1.5, 1.75, 2.0}) {
    models::HmcParams p;
    p.height_m = H;
    p.allowed_collisions = false;
    const models::ModelDescription d = models::buildHmc(p);
    const auto poses = models::forwardKinematics(d, Eigen::VectorXd::Zero(14));
    auto site = [&](const std::string& s) { return models::siteWorldPosition(d, poses, s); };
    EXPECT_NEAR((site("score_LS") - site("score_RS")).norm(), 0.220 * H, 1e-12);
    EXPECT_NEAR((site("score_LS") - site("score_LE")).norm(), 0.188 * H, 1e-12);
    EXPECT_NEAR((site("score_LE") - site("score_LW")).norm(), 0.145 * H, 1e-12);
    EXPECT_NEAR(site("score_HeadTop").z() - site("score_BT").z(), 0.370 * H, 1e-12);
    int primitives = 0;
    for (const models::BodyDesc& b : d.bodies())
      for (const models::GeomDesc& g : b.geoms) {
        EXPECT_TRUE(g.type == models::GeomType::Cylinder || g.type == models::GeomType::Sphere) << g.name;
        ++primitives;
      }
    EXPECT_EQ(primitives, 9);
  }
}

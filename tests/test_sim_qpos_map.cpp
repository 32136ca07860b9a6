// sim::QposMap: the explicit permutation between layout vectors (mm, rad) and MuJoCo qpos (m, rad).
#include <gtest/gtest.h>

#include <set>

#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/qpos_map.hpp"

using namespace mmmsim;

TEST(QposMap, MmmSeedOrderIsAPermutationOfQposWithSbAndVc7AfterPelvisAndVt6) {
  const sim::Model model = sim::Model::fromDescription(models::buildMmm());
  const sim::QposMap map(mmmLayout(), model);
  ASSERT_EQ(map.size(), 52);
  std::set<int> addresses(map.qposAddresses().begin(), map.qposAddresses().end());
  EXPECT_EQ(addresses.size(), 52u);
  EXPECT_EQ(*addresses.begin(), 0);
  EXPECT_EQ(*addresses.rbegin(), 51);
  // Seed vector: SB (BUN) at 6..8, VC7 (BLN) 9..11, P (BP) 12..14, VT6 (BT) 15..17.
  // MuJoCo is depth-first: root 0..5, BP 6..8, BT 9..11, BLN 12..14, BUN 15..17.
  EXPECT_EQ(map.qposAddress(6), 15);   // BUNx
  EXPECT_EQ(map.qposAddress(9), 12);   // BLNx
  EXPECT_EQ(map.qposAddress(12), 6);   // BPx
  EXPECT_EQ(map.qposAddress(15), 9);   // BTx
  EXPECT_NE(map.qposAddresses(), std::vector<int>([] {
              std::vector<int> id(52);
              for (int i = 0; i < 52; ++i) id[static_cast<size_t>(i)] = i;
              return id;
            }()));
  // Every entry lands on the joint its component names.
  for (int i = 0; i < 52; ++i)
    EXPECT_EQ(model->jnt_qposadr[model.requireJoint(mmmLayout()->componentName(i))], map.qposAddress(i));
}

TEST(QposMap, RoundTripConvertsMillimetresToMetres) {
  const sim::Model model = sim::Model::fromDescription(models::buildMmm());
  const sim::QposMap map(mmmLayout(), model);
  Eigen::VectorXd v(52), back(52), qpos = Eigen::VectorXd::Zero(52);
  for (int i = 0; i < 52; ++i) v[i] = 0.01 * (i + 1);
  v.head<3>() << 1142.97, -252.854, 973.526;  // mm
  map.toQpos(v, qpos);
  EXPECT_DOUBLE_EQ(qpos[model->jnt_qposadr[model.requireJoint("RTtz_joint")]], 0.973526);
  EXPECT_DOUBLE_EQ(qpos[model->jnt_qposadr[model.requireJoint("BUNz_joint")]], v[7]);
  map.fromQpos(qpos, back);
  for (int i = 0; i < 52; ++i) EXPECT_NEAR(back[i], v[i], 1e-12 * std::max(1.0, std::abs(v[i]))) << i;
  EXPECT_THROW(map.toQpos(Eigen::VectorXd::Zero(51), qpos), std::invalid_argument);
}

TEST(QposMap, Armar3LayoutIsTheQposOrder) {
  const sim::Model model = sim::Model::fromDescription(models::buildArmar3());
  const sim::QposMap map(models::armar3Layout(), model);
  ASSERT_EQ(map.size(), 27);
  for (int i = 0; i < 27; ++i) EXPECT_EQ(map.qposAddress(i), i) << models::armar3Layout()->componentName(i);
  EXPECT_DOUBLE_EQ(map.scale(0), 0.001);  // X_Platform in mm
  EXPECT_DOUBLE_EQ(map.scale(2), 1.0);    // Yaw_Platform in rad
}

TEST(QposMap, MissingComponentsAreAllNamed) {
  const sim::Model hmc = sim::Model::fromDescription(models::buildHmc());
  try {
    sim::QposMap map(mmmLayout(), hmc);
    FAIL();
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("RTtx_joint"), std::string::npos) << what;
    EXPECT_NE(what.find("BUNx_joint"), std::string::npos) << what;
    EXPECT_NE(what.find("RAy_joint"), std::string::npos) << what;
  }
  const sim::QposMap ok(hmcLayout(), hmc);
  EXPECT_EQ(ok.size(), 14);
}

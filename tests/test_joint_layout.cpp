#include <gtest/gtest.h>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/joint_layout.hpp"

using namespace mmmsim;

TEST(JointLayout, MmmHas52DofInSeedOrder) {
  const auto& L = *mmmLayout();
  EXPECT_EQ(L.dof(), 52);
  // SPEC §2 index table.
  const std::vector<std::pair<std::string, int>> offsets = {
      {"tRT", 0}, {"RT", 3}, {"SB", 6}, {"VC7", 9}, {"P", 12}, {"VT6", 15}, {"LSC", 18}, {"LS", 21},
      {"LE", 24}, {"LW", 26}, {"RSC", 28}, {"RS", 31}, {"RE", 34}, {"RW", 36}, {"LH", 38}, {"LK", 41},
      {"LA", 42}, {"RH", 45}, {"RK", 48}, {"RA", 49}};
  for (const auto& [name, offset] : offsets) EXPECT_EQ(L.at(name).offset, offset) << name;
  EXPECT_EQ(L.componentName(0), "RTtx_joint");
  EXPECT_EQ(L.componentName(3), "RTx_joint");
  EXPECT_EQ(L.componentName(4), "RTz_joint");
  EXPECT_EQ(L.componentName(5), "RTy_joint");
  EXPECT_EQ(L.componentName(6), "BUNx_joint");
  EXPECT_EQ(L.componentName(24), "LEx_joint");
  EXPECT_EQ(L.componentName(25), "LEz_joint");
  EXPECT_EQ(L.componentName(26), "LWx_joint");
  EXPECT_EQ(L.componentName(27), "LWy_joint");
  EXPECT_EQ(L.componentName(41), "LKx_joint");
  EXPECT_EQ(L.componentName(51), "RAy_joint");
  EXPECT_EQ(L.componentIndex("RSz_joint"), 32);
  EXPECT_EQ(L.componentIndex("nope"), -1);
  EXPECT_EQ(L.componentKind(2), JointKind::Translation);
  EXPECT_EQ(L.componentKind(3), JointKind::Rotation);
}

TEST(JointLayout, HmcHas14Dof) {
  const auto& L = *hmcLayout();
  EXPECT_EQ(L.dof(), 14);
  EXPECT_EQ(L.at("LE").offset, 9);
  EXPECT_EQ(L.at("RE").offset, 13);
  EXPECT_EQ(L.at("RS").offset, 10);
}

TEST(JointLayout, UnknownJointNamesTheLayout) {
  try {
    mmmLayout()->at("LX");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "unknown joint 'LX' in layout mmm");
  }
}

TEST(JointLayout, RejectsDuplicates) {
  EXPECT_THROW(hingeLayout("r", {"a", "a"}, {JointKind::Rotation, JointKind::Rotation}), std::invalid_argument);
  const auto L = hingeLayout("r", {"x", "yaw"}, {JointKind::Translation, JointKind::Rotation});
  EXPECT_EQ(L->dof(), 2);
  EXPECT_EQ(L->componentIndex("yaw"), 1);
}

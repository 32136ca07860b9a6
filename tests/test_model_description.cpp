// ModelDescription validation and ordering, and the MJCF writer (determinism, conventions).
#include <gtest/gtest.h>

#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;
using models::BodyDesc;
using models::ModelSpec;

namespace {
BodyDesc body(const std::string& name, int parent) {
  BodyDesc b;
  b.name = name;
  b.parent = parent;
  b.mass = 1;
  b.inertia = Eigen::Vector3d::Constant(0.01);
  models::JointDesc j;
  j.name = name + "_j";
  j.axis = Eigen::Vector3d::UnitX();
  j.range_lo = -1;
  j.range_hi = 1;
  b.joints.push_back(j);
  return b;
}
}  // namespace

TEST(ModelDescription, BodiesAreStoredDepthFirstSoJointsAreInQposOrder) {
  ModelSpec s;
  s.name = "tree";
  s.bodies = {body("root", -1), body("a", 0), body("b", 0), body("a1", 1)};
  const models::ModelDescription d(s);
  EXPECT_EQ(d.body(0).name, "root");
  EXPECT_EQ(d.body(1).name, "a");
  EXPECT_EQ(d.body(2).name, "a1");
  EXPECT_EQ(d.body(2).parent, 1);
  EXPECT_EQ(d.body(3).name, "b");
  EXPECT_EQ(d.body(3).parent, 0);
  EXPECT_EQ(d.jointNames(), (std::vector<std::string>{"root_j", "a_j", "a1_j", "b_j"}));
  const sim::Model m = sim::Model::fromDescription(d);
  for (int i = 0; i < 4; ++i) EXPECT_EQ(m->jnt_qposadr[m.requireJoint(d.joint(i).name)], i);
}

TEST(ModelDescription, InvalidInputIsRejectedWithTheName) {
  auto expectInvalid = [](ModelSpec s, const std::string& needle) {
    try {
      models::ModelDescription d(std::move(s));
      ADD_FAILURE() << "accepted; expected an error mentioning " << needle;
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  ModelSpec s;
  s.name = "bad";
  s.bodies = {body("root", -1), body("root", 0)};
  expectInvalid(s, "duplicate body name 'root'");
  s.bodies = {body("root", -1), body("child", 5)};
  expectInvalid(s, "child");
  s.bodies = {body("root", -1)};
  s.bodies[0].mass = 0;
  expectInvalid(s, "has joints but no mass");
  s.bodies = {body("root", -1)};
  s.bodies[0].joints[0].range_lo = 2;
  expectInvalid(s, "root_j");
  s.bodies = {body("root", -1)};
  s.bodies[0].joints[0].axis.setZero();
  expectInvalid(s, "zero axis");
  s.bodies = {body("root", -1)};
  s.excludes = {{"root", "ghost", "why"}};
  expectInvalid(s, "ghost");
}

TEST(MjcfWriter, OutputIsDeterministicAndFollowsTheConventions) {
  const std::string a = models::writeMjcf(models::buildArmar3()), b = models::writeMjcf(models::buildArmar3());
  EXPECT_EQ(a, b);
  EXPECT_NE(a.find("<compiler angle=\"radian\" autolimits=\"true\""), std::string::npos);
  EXPECT_NE(a.find("<exclude body1="), std::string::npos);
  EXPECT_EQ(models::writeMjcf(models::buildMmm()), models::writeMjcf(models::buildMmm()));
  EXPECT_EQ(models::writeMjcf(models::buildHmc()), models::writeMjcf(models::buildHmc()));
  models::MmmParams tall;
  tall.height_m = 1.9;
  EXPECT_NE(models::writeMjcf(models::buildMmm(tall)), models::writeMjcf(models::buildMmm()));
  // A multi-DoF joint is several hinges in one body in the order x, z, y.
  const std::string mmm = models::writeMjcf(models::buildMmm());
  const size_t x = mmm.find("name=\"LSx_joint\""), z = mmm.find("name=\"LSz_joint\""), y = mmm.find("name=\"LSy_joint\"");
  ASSERT_NE(x, std::string::npos);
  EXPECT_LT(x, z);
  EXPECT_LT(z, y);
  EXPECT_EQ(mmm.substr(x, y - x).find("<body"), std::string::npos);  // same body
}

TEST(MjcfWriter, WhatItWritesCompilesBackToTheSameNumbers) {
  const models::ModelDescription d = models::buildHmc();
  const sim::Model m = sim::Model::fromMjcf(models::writeMjcf(d));
  ASSERT_EQ(m->nbody, d.bodyCount() + 1);
  for (int b = 0; b < d.bodyCount(); ++b) {
    EXPECT_DOUBLE_EQ(m->body_mass[b + 1], d.body(b).mass) << d.body(b).name;
    for (int k = 0; k < 3; ++k) EXPECT_DOUBLE_EQ(m->body_pos[3 * (b + 1) + k], d.body(b).pos[k]);
  }
  // Visual geoms never collide.
  const models::ModelDescription a = models::buildArmar3();
  const sim::Model ma = sim::Model::fromDescription(a);
  int visual = 0;
  for (int g = 0; g < ma->ngeom; ++g)
    if (ma->geom_group[g] == 1) {
      ++visual;
      EXPECT_EQ(ma->geom_contype[g], 0);
      EXPECT_EQ(ma->geom_conaffinity[g], 0);
    }
  EXPECT_EQ(visual, 2);  // the eyeballs
}

// MMM model: anthropometry (SPEC §2 fractions for several heights), KIT limits, masses, marker
// sets (KIT offsets compared with mmm.xml), scoring sites, joint names.
#include <gtest/gtest.h>
#include <tinyxml2.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/forward_kinematics.hpp"
#include "mmmsim/models/mjcf_writer.hpp"
#include "mmmsim/models/mmm_markers.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;
using Eigen::Vector3d;

namespace {

models::ModelDescription bare(double H, double M = 70) {
  models::MmmParams p;
  p.height_m = H;
  p.mass_kg = M;
  p.allowed_collisions = false;
  return models::buildMmm(p);
}

Vector3d site(const models::ModelDescription& d, const std::vector<models::Pose>& poses, const std::string& name) {
  return models::siteWorldPosition(d, poses, name);
}

}  // namespace

class MmmHeights : public ::testing::TestWithParam<double> {};

TEST_P(MmmHeights, SegmentLengthsAreTheSpecFractionsOfH) {
  const double H = GetParam();
  const models::ModelDescription d = bare(H);
  Eigen::VectorXd q = Eigen::VectorXd::Zero(52);
  q[d.jointIndex("RTtz_joint")] = 0.530 * H;  // standing on the floor
  const auto poses = models::forwardKinematics(d, q);
  auto p = [&](const std::string& name) { return site(d, poses, "score_" + name); };
  const double tol = 1e-12;
  EXPECT_NEAR(p("root").z(), 0.530 * H, tol);
  EXPECT_NEAR((p("BP") - p("root")).z(), 0.040 * H, tol);
  EXPECT_NEAR((p("BT") - p("BP")).z(), 0.060 * H, tol);
  EXPECT_NEAR((p("BLN") - p("BT")).z(), 0.210 * H, tol);
  EXPECT_NEAR((p("BUN") - p("BLN")).z(), 0.030 * H, tol);
  EXPECT_NEAR(p("HeadTop").z(), 1.000 * H, tol);
  for (const std::string s : {"L", "R"}) {
    const double side = s == "L" ? -1.0 : 1.0;
    EXPECT_NEAR((p(s + "SC") - p("BT")).z(), 0.188 * H, tol);
    EXPECT_NEAR((p(s + "SC") - p("BT")).x(), side * 0.087 * H, tol);
    EXPECT_NEAR((p(s + "S") - p(s + "SC")).x(), side * 0.023 * H, tol);
    EXPECT_NEAR((p(s + "S") - p(s + "E")).norm(), 0.188 * H, tol);
    EXPECT_NEAR((p(s + "E") - p(s + "W")).norm(), 0.145 * H, tol);
    EXPECT_NEAR((p(s + "W") - p(s + "Fingertip")).norm(), 0.108 * H, tol);
    EXPECT_NEAR((p(s + "H") - p("root")).x(), side * 0.052 * H, tol);
    EXPECT_NEAR((p(s + "H") - p(s + "K")).norm(), 0.245 * H, tol);
    EXPECT_NEAR((p(s + "K") - p(s + "A")).norm(), 0.246 * H, tol);
    EXPECT_NEAR(p(s + "Sole").z(), 0.0, tol);
    EXPECT_NEAR(p(s + "S").z(), 0.818 * H, tol);
  }
  EXPECT_NEAR(d.totalMass(), 70.0, 1e-9);
}

INSTANTIATE_TEST_SUITE_P(Heights, MmmHeights, ::testing::Values(1.5, 1.75, 2.0));

TEST(Mmm, JointNamesAreTheLayoutComponentsAndEveryJointFrameIsWorldAligned) {
  const models::ModelDescription d = bare(1.75);
  ASSERT_EQ(d.dof(), 52);
  for (const std::string& c : mmmLayout()->componentNames()) EXPECT_GE(d.jointIndex(c), 0) << c;
  const auto poses = models::forwardKinematics(d, Eigen::VectorXd::Zero(52));
  for (const models::Pose& pose : poses) EXPECT_TRUE(pose.R.isIdentity(0));
  // Root: slides then hinges x, z, y (X'Z'Y').
  const std::vector<std::string> root = {"RTtx_joint", "RTty_joint", "RTtz_joint", "RTx_joint", "RTz_joint", "RTy_joint"};
  for (int i = 0; i < 6; ++i) EXPECT_EQ(d.joint(i).name, root[static_cast<size_t>(i)]);
}

TEST(Mmm, KitJointLimitsAreTheMjcfRanges) {
  // kinematics_facts §2.2, degrees.
  const std::map<std::string, std::pair<double, double>> kit = {
      {"BPx", {-50, 35}},  {"BPz", {-45, 45}},  {"BPy", {-20, 20}},  {"BTx", {-35, 27}},  {"BTz", {-36, 36}},
      {"BTy", {-20, 20}},  {"BLNx", {-45, 15}}, {"BLNz", {-15, 15}}, {"BLNy", {-20, 20}}, {"BUNx", {-20, 30}},
      {"BUNz", {-20, 20}}, {"BUNy", {-15, 15}}, {"LSCx", {0, 0}},    {"LSCz", {-20, 20}}, {"LSCy", {-20, 20}},
      {"RSCx", {0, 0}},    {"RSCz", {-20, 20}}, {"RSCy", {-20, 20}}, {"LSx", {-70, 190}}, {"LSz", {-70, 60}},
      {"LSy", {0, 160}},   {"RSx", {-70, 190}}, {"RSz", {-60, 70}},  {"RSy", {-160, 0}},  {"LEx", {0, 160}},
      {"LEz", {-90, 90}},  {"REx", {0, 160}},   {"REz", {-90, 90}},  {"LWx", {-30, 20}},  {"LWy", {-70, 90}},
      {"RWx", {-30, 20}},  {"RWy", {-90, 70}},  {"LHx", {-50, 95}},  {"LHz", {-45, 45}},  {"LHy", {-20, 65}},
      {"RHx", {-50, 95}},  {"RHz", {-45, 45}},  {"RHy", {-65, 20}},  {"LKx", {-130, 0}},  {"RKx", {-130, 0}},
      {"LAx", {-40, 30}},  {"LAz", {-30, 30}},  {"LAy", {-20, 20}},  {"RAx", {-40, 30}},  {"RAz", {-30, 30}},
      {"RAy", {-20, 20}},
  };
  const sim::Model m = sim::Model::fromDescription(bare(1.75));
  for (const auto& [name, range] : kit) {
    const int j = m.requireJoint(name + "_joint");
    EXPECT_TRUE(m->jnt_limited[j]) << name;
    // Locked joints (0..0) are widened by 1e-6 rad: MuJoCo 2.2.2 rejects lo = hi.
    const double tol = range.first == range.second ? 1e-6 + 1e-15 : 1e-12;
    EXPECT_NEAR(m->jnt_range[2 * j], range.first * M_PI / 180, tol) << name;
    EXPECT_NEAR(m->jnt_range[2 * j + 1], range.second * M_PI / 180, tol) << name;
  }
  EXPECT_EQ(kit.size(), 46u);  // + 6 unlimited root DoF = 52
  for (const char* root : {"RTtx_joint", "RTx_joint", "RTy_joint"}) EXPECT_FALSE(m->jnt_limited[m.requireJoint(root)]);
}

TEST(Mmm, SegmentMassesScaleWithBodyMass) {
  const models::ModelDescription d = bare(1.75, 80);
  EXPECT_NEAR(d.totalMass(), 80.0, 1e-9);
  EXPECT_NEAR(d.body(d.bodyIndex("LH")).mass, 0.14 * 80, 1e-12);   // thigh
  EXPECT_NEAR(d.body(d.bodyIndex("LS")).mass, 0.027 * 80, 1e-12);  // upper arm
  EXPECT_NEAR(d.body(d.bodyIndex("BUN")).mass, 0.07 * 80, 1e-12);  // head
}

TEST(Mmm, MarkerSetsHaveTheirSitesAndKitOffsetsAreThoseOfMmmXml) {
  const models::ModelDescription d = bare(1.75);
  int kit = 0, cmu = 0, scoring = 0;
  for (const models::BodyDesc& b : d.bodies())
    for (const models::SiteDesc& s : b.sites) {
      kit += s.name.rfind("kit_", 0) == 0;
      cmu += s.name.rfind("cmu_", 0) == 0;
      scoring += s.kind == models::SiteKind::Scoring;
    }
  EXPECT_EQ(kit, 53);
  EXPECT_EQ(cmu, 41);
  EXPECT_EQ(scoring, 19 + 1 + 4 + 2);  // 19 joint centres (root included), head top, 2 hands + 2 fingertips, 2 soles
  EXPECT_EQ(models::kitMarkers().size(), 53u);
  EXPECT_EQ(models::cmuMarkers().size(), 41u);

  const std::filesystem::path file = std::filesystem::path(MMMSIM_SHARED_DIR) / "data/external/mmm/mmm.xml";
  if (!std::filesystem::exists(file)) GTEST_SKIP() << "no " << file;
  tinyxml2::XMLDocument doc;
  ASSERT_EQ(doc.LoadFile(file.c_str()), tinyxml2::XML_SUCCESS);
  std::map<std::string, std::pair<std::string, Vector3d>> in_file;
  for (auto* node = doc.RootElement()->FirstChildElement("RobotNode"); node; node = node->NextSiblingElement("RobotNode"))
    for (auto* sensor = node->FirstChildElement("Sensor"); sensor; sensor = sensor->NextSiblingElement("Sensor")) {
      auto* m = sensor->FirstChildElement("Transform")->FirstChildElement("Matrix4x4");
      Vector3d off;
      int i = 0;
      for (const char* row : {"row1", "row2", "row3"}) off[i++] = m->FirstChildElement(row)->DoubleAttribute("c4");
      in_file[std::string(sensor->Attribute("name")).substr(7)] = {node->Attribute("name"), off};
    }
  ASSERT_EQ(in_file.size(), 53u);
  for (const models::MarkerDef& mk : models::kitMarkers()) {
    ASSERT_TRUE(in_file.count(mk.label)) << mk.label;
    EXPECT_EQ(in_file[mk.label].first, mk.kit_node) << mk.label;
    EXPECT_LT((in_file[mk.label].second - mk.offset_mm).norm(), 1e-9) << mk.label;
  }
}

TEST(Mmm, MarkersScaleWithHeight) {
  const auto a = bare(1.5), b = bare(2.0);
  const auto pa = models::forwardKinematics(a, Eigen::VectorXd::Zero(52));
  const auto pb = models::forwardKinematics(b, Eigen::VectorXd::Zero(52));
  for (const char* s : {"kit_LSHO", "kit_RTOE", "cmu_LFHD", "cmu_RWRB"})
    EXPECT_LT((site(a, pa, s) / 1.5 - site(b, pb, s) / 2.0).norm(), 1e-12) << s;
  // Head markers sit on the head, toes at the front of the foot (zero pose, root at the origin).
  EXPECT_GT(site(b, pb, "kit_LFHD").z(), 0.40 * 2.0);
  EXPECT_GT(site(b, pb, "kit_LTOE").y(), 0.05 * 2.0);
  EXPECT_LT(site(b, pb, "kit_LTOE").x(), 0.0);  // left = −x
}

TEST(Mmm, BadParametersThrow) {
  models::MmmParams p;
  p.height_m = 0;
  EXPECT_THROW(models::buildMmm(p), std::invalid_argument);
  p.height_m = 1.75;
  p.mass_kg = -1;
  EXPECT_THROW(models::buildMmm(p), std::invalid_argument);
}

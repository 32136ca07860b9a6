// Allowed-collision list (SPEC §4): every excluded pair has its reason, nothing else is
// excluded, and no checked pair is in contact in any model's zero pose.
#include <gtest/gtest.h>

#include <set>

#include "mmmsim/models/allowed_collisions.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/hmc_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

using namespace mmmsim;

namespace {

std::vector<models::ModelDescription> bareModels() {
  models::MmmParams mp;
  mp.allowed_collisions = false;
  models::Armar3Params ap;
  ap.allowed_collisions = false;
  models::HmcParams hp;
  hp.allowed_collisions = false;
  return {models::buildMmm(mp), models::buildArmar3(ap), models::buildHmc(hp)};
}

models::JointDesc joint(const std::string& name, models::JointType type, const Eigen::Vector3d& axis, double lo, double hi) {
  models::JointDesc j;
  j.name = name;
  j.type = type;
  j.axis = axis;
  j.range_lo = lo;
  j.range_hi = hi;
  return j;
}

}  // namespace

TEST(AllowedCollisions, NoCheckedPairTouchesInTheZeroPose) {
  for (const models::ModelDescription& bare : bareModels()) {
    models::AcmReport report;
    const models::ModelDescription d = models::withAllowedCollisions(bare, {}, &report);
    const sim::Model m = sim::Model::fromDescription(d);
    EXPECT_EQ(m.warning(), "") << d.name();
    sim::Data data(m);
    std::vector<double> q0(static_cast<size_t>(m.nq()), 0.0);
    data.setQpos(q0.data(), true);
    for (int i = 0; i < data->ncon; ++i)
      ADD_FAILURE() << d.name() << ": contact " << mj_id2name(m.get(), mjOBJ_GEOM, data->contact[i].geom1) << " / "
                    << mj_id2name(m.get(), mjOBJ_GEOM, data->contact[i].geom2);
    EXPECT_EQ(data->ncon, 0) << d.name();
    EXPECT_FALSE(report.checked.empty()) << d.name();
  }
}

TEST(AllowedCollisions, EveryExclusionHasItsReasonAndNoOtherPairIsExcluded) {
  for (const models::ModelDescription& bare : bareModels()) {
    models::AcmReport report;
    const models::ModelDescription d = models::withAllowedCollisions(bare, {}, &report);
    std::set<std::pair<std::string, std::string>> reported;
    for (const models::AcmEntry& e : report.excluded) {
      reported.insert({e.body1, e.body2});
      switch (e.reason) {
        case models::ExcludeReason::Adjacent: EXPECT_EQ(e.text, "adjacent"); break;
        case models::ExcludeReason::ZeroPose: EXPECT_EQ(e.text.rfind("zero pose", 0), 0u) << e.text; break;
        case models::ExcludeReason::Always:
          EXPECT_GE(e.sample_fraction, 0.95);
          EXPECT_NE(e.text.find("% of"), std::string::npos) << e.text;
          break;
      }
    }
    // The MJCF excludes are exactly the report's pairs, each with its reason text.
    ASSERT_EQ(d.excludes().size(), report.excluded.size()) << d.name();
    for (size_t i = 0; i < d.excludes().size(); ++i) {
      EXPECT_TRUE(reported.count({d.excludes()[i].body1, d.excludes()[i].body2}));
      EXPECT_EQ(d.excludes()[i].reason, report.excluded[i].text);
    }
    // Excluded and checked pairs are disjoint and cover every pair of bodies with collision geoms.
    std::set<std::string> colliding;
    for (const models::BodyDesc& b : d.bodies())
      for (const models::GeomDesc& g : b.geoms)
        if (g.role == models::GeomRole::Collision) colliding.insert(b.name);
    const size_t n = colliding.size();
    EXPECT_EQ(report.excluded.size() + report.checked.size(), n * (n - 1) / 2) << d.name();
    for (const auto& pair : report.checked) EXPECT_FALSE(reported.count(pair)) << pair.first << " " << pair.second;
  }
}

TEST(AllowedCollisions, SafetyRelevantPairsStayChecked) {
  auto checked = [](const models::AcmReport& r, const std::string& a, const std::string& b) {
    for (const auto& [x, y] : r.checked)
      if ((x == a && y == b) || (x == b && y == a)) return true;
    return false;
  };
  const auto models_ = bareModels();
  models::AcmReport mmm, armar;
  models::withAllowedCollisions(models_[0], {}, &mmm);
  models::withAllowedCollisions(models_[1], {}, &armar);
  EXPECT_TRUE(checked(mmm, "LW", "RW"));    // clap
  EXPECT_TRUE(checked(mmm, "LW", "BUN"));   // touch head
  EXPECT_TRUE(checked(mmm, "LE", "BT"));    // forearm through the chest
  EXPECT_TRUE(checked(armar, "Hand_L", "Hand_R"));
  EXPECT_TRUE(checked(armar, "Hand_L", "Head_Tilt"));
  EXPECT_TRUE(checked(armar, "Underarm_L", "Hip_Yaw"));
  EXPECT_TRUE(checked(armar, "Hand_R", "Platform"));
}

TEST(AllowedCollisions, IsDeterministicForASeedAndReportsAsTextAndJson) {
  const auto d = bareModels()[2];
  models::AcmOptions o;
  o.samples = 300;
  const models::AcmReport a = models::computeAllowedCollisions(d, o), b = models::computeAllowedCollisions(d, o);
  EXPECT_EQ(models::formatAcmReportText(a), models::formatAcmReportText(b));
  EXPECT_EQ(models::formatAcmReportJson(a), models::formatAcmReportJson(b));
  EXPECT_NE(models::formatAcmReportText(a).find("exclude torso LS: adjacent"), std::string::npos);
  EXPECT_NE(models::formatAcmReportJson(a).find("\"reason\": \"adjacent\""), std::string::npos);
}

TEST(AllowedCollisions, AZeroPoseOverlapIsExcludedWithThatReason) {
  // Two sibling bodies whose spheres overlap at q = 0 but separate when one turns.
  models::ModelSpec s;
  s.name = "pair";
  models::BodyDesc base;
  base.name = "base";
  base.mass = 1;
  base.inertia = Eigen::Vector3d::Constant(0.01);
  base.joints.push_back(joint("slide", models::JointType::Slide, Eigen::Vector3d::UnitX(), -0.1, 0.1));
  models::BodyDesc a = base, b = base;
  a.name = "a";
  a.parent = 0;
  a.joints = {joint("ha", models::JointType::Hinge, Eigen::Vector3d::UnitZ(), -3, 3)};
  models::GeomDesc g;
  g.name = "ga";
  g.type = models::GeomType::Sphere;
  g.size = Eigen::Vector3d(0.1, 0, 0);
  g.pos = Eigen::Vector3d(0.5, 0, 0);
  a.geoms.push_back(g);
  b.name = "b";
  b.parent = 0;
  b.joints = {joint("hb", models::JointType::Hinge, Eigen::Vector3d::UnitZ(), -3, 3)};
  g.name = "gb";
  g.pos = Eigen::Vector3d(0.55, 0, 0);
  b.geoms.push_back(g);
  s.bodies = {base, a, b};
  const models::AcmReport r = models::computeAllowedCollisions(models::ModelDescription(s));
  ASSERT_EQ(r.excluded.size(), 1u);
  EXPECT_EQ(r.excluded[0].reason, models::ExcludeReason::ZeroPose);
  EXPECT_LT(r.excluded[0].sample_fraction, 0.5);
  EXPECT_TRUE(r.checked.empty());
}

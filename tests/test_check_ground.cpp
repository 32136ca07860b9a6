// The ground checks on the Unitree G1 (GROUND_PENETRATION, FLOATING, FOOT_SKATING) and what G1
// brings to the other checks (floating base as six columns, self-collision from the scene's
// <pair>s): a clean standing trajectory passes everything; each injected violation fails with its
// code at its frames and nothing else, over several seeds and both 50 and 100 Hz.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <set>

#include "g1_fixtures.hpp"
#include "mmmsim/sim/contact_tuning.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/ground_track.hpp"

namespace mmmsim {
namespace {

using test::g1Column;
using test::g1Robot;
using validate::ReasonCode;
using validate::Violation;

validate::RobotCheck checkG1(const Motion& m) { return validate::checkOnRobot(g1Robot(), m); }

std::string describe(const validate::RobotCheck& c) {
  std::string s;
  for (const Violation& v : c.result.violations)
    s += std::string(validate::codeName(v.code)) + " " + std::to_string(v.frame_first) + "-" + std::to_string(v.frame_last) + " value " +
         std::to_string(v.value) + "; ";
  return s;
}

/// The foot's height above the floor [mm] at the first frame of `m`.
double footHeight_mm(const Motion& m, int foot) {
  const validate::RobotCheck c = checkG1(m);
  return validate::trackGround(*g1Robot()->model.get(), c.trajectory, *g1Robot()->ground).foot_height_m(0, foot) * 1e3;
}

struct Case {
  unsigned seed;
  double rate_hz;
};
const Case kCases[] = {{1, 100}, {2, 100}, {3, 50}, {4, 50}, {5, 100}, {6, 50}};

TEST(CheckGround, DefinitionGivesSixBaseColumnsFirstAndActuatorTorques) {
  const validate::Robot& r = *g1Robot();
  ASSERT_EQ(r.layout->dof(), 35);  // 6 base columns + 29 hinges (nq 36 with the quaternion)
  const auto& base = models::floatingBaseColumns();
  for (int i = 0; i < 6; ++i) {
    EXPECT_EQ(r.layout->componentName(i), base[static_cast<size_t>(i)]);
    EXPECT_EQ(r.layout->componentKind(i), i < 3 ? JointKind::Translation : JointKind::Rotation);
  }
  ASSERT_TRUE(r.ground);
  EXPECT_EQ(r.ground->feet.size(), 2u);
  EXPECT_EQ(r.ground->robot_geoms.size(), 27u);  // every geom of the robot is in a <pair>
  const validate::RobotCheck c = checkG1(test::g1CleanMotion(1));
  const validate::Limits& l = c.limits;
  EXPECT_EQ(l.joint[static_cast<size_t>(g1Column("left_knee_joint"))].torque, 139.0);
  EXPECT_EQ(l.joint[static_cast<size_t>(g1Column("right_wrist_yaw_joint"))].torque, 5.0);
  EXPECT_EQ(l.joint[static_cast<size_t>(g1Column("waist_yaw_joint"))].torque, 88.0);
  EXPECT_EQ(l.joint[0].torque, validate::kUnlimited);  // the base has no actuator
}

TEST(CheckGround, HomeStandsOnTheFloor) {
  const Motion m = test::g1CleanMotion(1);
  for (int foot = 0; foot < 2; ++foot) {
    const double h = footHeight_mm(m, foot);
    std::printf("home: foot %d sole %.3f mm above the floor\n", foot, h);
    EXPECT_GT(h, -1.0) << "foot " << foot;
    EXPECT_LT(h, 5.0) << "foot " << foot;
  }
}

TEST(CheckGround, FootHeightIsMujocosPlaneDistance) {
  // The analytic lowest point of each foot capsule equals MuJoCo's own plane–capsule distance
  // (mj_collision on the scene's foot–floor pairs with a large margin), over random leg poses.
  const validate::Robot& r = *g1Robot();
  sim::ModelCopy copy(*r.model.get(), "g1", [](mjModel& m) { sim::tuneForContactQueries(m, 1.0); });
  mjModel* m = copy.model();
  mjData* d = copy.data();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-0.25, 0.25);
  const Eigen::VectorXd home = test::g1HomeRow();
  int compared = 0;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::VectorXd row = home;
    for (int c = 6; c < row.size(); ++c) row[c] += u(rng);
    row[4] += u(rng), row[5] += u(rng);  // pitch and roll of the base
    for (int i = 0; i < r.layout->dof(); ++i)
      d->qpos[m->jnt_qposadr[r.model.jointId(r.layout->componentName(i))]] = i < 3 ? row[i] / 1000 : row[i];
    mj_kinematics(m, d);
    mj_collision(m, d);
    for (int c = 0; c < d->ncon; ++c) {
      const mjContact& con = d->contact[c];
      const int floor = r.ground->floor_geom;
      if (con.geom1 != floor && con.geom2 != floor) continue;
      const int g = con.geom1 == floor ? con.geom2 : con.geom1;
      if (m->geom_type[g] != mjGEOM_CAPSULE && m->geom_type[g] != mjGEOM_SPHERE) continue;
      // MuJoCo reports the capsule's two end points; the lowest point is the smaller distance.
      double mujoco = INFINITY;
      for (int c2 = 0; c2 < d->ncon; ++c2)
        if ((d->contact[c2].geom1 == g || d->contact[c2].geom2 == g) && (d->contact[c2].geom1 == floor || d->contact[c2].geom2 == floor))
          mujoco = std::min(mujoco, static_cast<double>(d->contact[c2].dist));
      EXPECT_NEAR(validate::lowestPointAboveFloor_m(*m, *d, g, floor), mujoco, 1e-9) << mj_id2name(m, mjOBJ_GEOM, g);
      ++compared;
    }
  }
  EXPECT_GT(compared, 100);
}

TEST(CheckGround, CleanStandingMotionPasses) {
  for (const Case& c : kCases) {
    const validate::RobotCheck r = checkG1(test::g1CleanMotion(c.seed, c.rate_hz));
    EXPECT_TRUE(r.result.pass) << "seed " << c.seed << ": " << describe(r);
    EXPECT_TRUE(r.result.violations.empty());
  }
}

TEST(CheckGround, FootPushedIntoTheFloorIsGroundPenetrationAtThoseFrames) {
  for (const Case& c : kCases) {
    Motion m = test::g1CleanMotion(c.seed, c.rate_hz);
    std::mt19937 rng(c.seed);
    const std::string side = rng() % 2 ? "left" : "right";
    const int n = 3 + static_cast<int>(rng() % 20), first = 10 + static_cast<int>(rng() % (m.frameCount() - n - 20));
    const double h0_mm = footHeight_mm(m, side == "left" ? 0 : 1);
    // 20 mm into the floor: the leg cannot stretch that far, so the whole robot goes down and the
    // other foot is lifted back onto the floor (its knee bends more).
    const std::string other = side == "left" ? "right" : "left";
    const double down_mm = h0_mm + 20.0;
    for (int k = first; k < first + n; ++k) {
      m.frames(k, g1Column("base_z")) -= down_mm;
      m.frames.row(k) = test::g1MoveFoot(m.frames.row(k).transpose(), other, {0, 0, down_mm * 1e-3}).transpose();
    }
    const validate::RobotCheck r = checkG1(m);
    EXPECT_FALSE(r.result.pass);
    ASSERT_FALSE(r.result.violations.empty()) << "seed " << c.seed;
    const mjModel* model = g1Robot()->model.get();
    const int foot_body = mj_name2id(model, mjOBJ_BODY, (side + "_ankle_roll_link").c_str());
    double deepest = 0;
    for (const Violation& v : r.result.violations) {
      EXPECT_EQ(v.code, ReasonCode::GroundPenetration) << "seed " << c.seed << ": " << describe(r);
      EXPECT_EQ(v.frame_first, first);
      EXPECT_EQ(v.frame_last, first + n - 1);
      const int geom = v.geom_a == g1Robot()->ground->floor_geom ? v.geom_b : v.geom_a;
      EXPECT_EQ(model->geom_bodyid[geom], foot_body) << "only that foot";
      deepest = std::min(deepest, v.value);
    }
    EXPECT_NEAR(deepest, -22.0, 2.5) << "the foot box sits 2 mm below the sole capsules";
  }
}

TEST(CheckGround, StanceFootSlid50mmIsFootSkatingAtItsFrames) {
  for (const Case& c : kCases) {
    Motion m = test::g1CleanMotion(c.seed, c.rate_hz);
    std::mt19937 rng(c.seed + 100);
    const std::string side = rng() % 2 ? "left" : "right";
    const int n = 10 + static_cast<int>(rng() % 30), first = 10 + static_cast<int>(rng() % (m.frameCount() - n - 20));
    const double angle = std::uniform_real_distribution<double>(0, 2 * M_PI)(rng);
    const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0);
    // Slides linearly over frames first … first + n − 1, then stays where it got to.
    for (int k = first; k < m.frameCount(); ++k) {
      const double s = std::min(1.0, (k - first + 1.0) / n);
      m.frames.row(k) = test::g1MoveFoot(m.frames.row(k).transpose(), side, 0.050 * s * dir).transpose();
    }
    const validate::RobotCheck r = checkG1(m);
    EXPECT_FALSE(r.result.pass);
    ASSERT_EQ(r.result.violations.size(), 1u) << "seed " << c.seed << ": " << describe(r);
    const Violation& v = r.result.violations[0];
    EXPECT_EQ(v.code, ReasonCode::FootSkating);
    EXPECT_EQ(v.site, mj_name2id(g1Robot()->model.get(), mjOBJ_SITE, (side + "_foot").c_str()));
    EXPECT_EQ(v.frame_first, first - 1);
    EXPECT_EQ(v.frame_last, first + n - 1);
    EXPECT_NEAR(v.value, 50.0, 0.01);
    EXPECT_EQ(v.limit, 20.0);
  }
}

TEST(CheckGround, MotionLifted300mmFor1sIsFloatingAtThoseFrames) {
  for (const Case& c : kCases) {
    Motion m = test::g1CleanMotion(c.seed, c.rate_hz);
    std::mt19937 rng(c.seed + 200);
    const int n = static_cast<int>(std::lround(c.rate_hz));  // 1 s
    const int first = 5 + static_cast<int>(rng() % (m.frameCount() - n - 10));
    for (int k = first; k < first + n; ++k) m.frames(k, g1Column("base_z")) += 300.0;
    const validate::RobotCheck r = checkG1(m);
    EXPECT_FALSE(r.result.pass);
    ASSERT_EQ(r.result.violations.size(), 1u) << "seed " << c.seed << ": " << describe(r);
    const Violation& v = r.result.violations[0];
    EXPECT_EQ(v.code, ReasonCode::Floating);
    EXPECT_EQ(v.frame_first, first);
    EXPECT_EQ(v.frame_last, first + n - 1);
    EXPECT_NEAR(v.value, 1000.0 - 1000.0 / c.rate_hz, 1e-6);  // first to last lifted frame
    EXPECT_EQ(v.limit, 500.0);
  }
}

TEST(CheckGround, ANonFiniteFrameIsNonFiniteOnlyAndFailsClosed) {
  Motion m = test::g1CleanMotion(2);
  m.frames(150, g1Column("base_z")) = NAN;
  const validate::RobotCheck r = checkG1(m);
  EXPECT_FALSE(r.result.pass);
  ASSERT_EQ(r.result.violations.size(), 1u) << describe(r);
  EXPECT_EQ(r.result.violations[0].code, ReasonCode::NonFinite);
}

TEST(CheckGround, ShortHopBelowTheLimitIsNotFloating) {
  Motion m = test::g1CleanMotion(1);
  for (int k = 100; k < 140; ++k) m.frames(k, g1Column("base_z")) += 300.0;  // 0.39 s
  EXPECT_TRUE(checkG1(m).result.pass) << describe(checkG1(m));
}

TEST(CheckGround, SelfCollisionUsesTheScenesPairsNotTheFloor) {
  // Left hand swung into the torso (a <pair> of scene.xml): SELF_COLLISION; the feet standing on
  // the floor (also <pair>s) are never self-collisions.
  Motion m = test::g1CleanMotion(1);
  const Eigen::VectorXd home = test::g1HomeRow();
  const int roll = g1Column("left_shoulder_roll_joint"), yaw = g1Column("left_shoulder_yaw_joint");
  std::set<std::string> pairs;
  for (int k = 0; k < m.frameCount(); ++k) m.frames.row(k) = home.transpose();
  // A smooth swing: the hand crosses in front of the chest.
  for (int k = 100; k < 200; ++k) {
    const double s = std::sin(M_PI * (k - 100) / 100.0);
    m.frames(k, roll) = home[roll] - 1.2 * s;
    m.frames(k, yaw) = home[yaw] - 1.0 * s;
  }
  const validate::RobotCheck r = checkG1(m);
  const mjModel* model = g1Robot()->model.get();
  int self = 0;
  for (const Violation& v : r.result.violations) {
    if (v.code != ReasonCode::SelfCollision) continue;
    ++self;
    pairs.insert(validate::geomName(*model, v.geom_a) + "/" + validate::geomName(*model, v.geom_b));
    EXPECT_NE(v.geom_a, g1Robot()->ground->floor_geom);
  }
  EXPECT_GT(self, 0) << describe(r);
  std::string all;
  for (const std::string& p : pairs) all += p + " ";
  EXPECT_NE(all.find("torso_collision"), std::string::npos) << all;
}

}  // namespace
}  // namespace mmmsim

// The dynamics checks (`check --dynamics`): TORQUE_LIMIT from inverse dynamics and BALANCE (the
// contact wrench a motion needs against what the stance feet can push), on the Unitree G1 and on
// ARMAR-III; the inverse-dynamics pass itself (standing still: the feet carry the weight under the
// centre of mass), its NNLS and support-polygon helpers.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>

#include "g1_fixtures.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/dynamics_track.hpp"
#include "mmmsim/validate/nnls.hpp"
#include "mmmsim/validate/support_polygon.hpp"

namespace mmmsim {
namespace {

using test::g1Column;
using test::g1Robot;
using validate::ReasonCode;
using validate::Violation;

validate::RobotCheck checkG1(const Motion& m, bool dynamics = true) {
  validate::RobotCheckSettings s;
  s.options.dynamics = dynamics;
  return validate::checkOnRobot(g1Robot(), m, s);
}

std::string describe(const validate::RobotCheck& c) {
  std::string s;
  for (const Violation& v : c.result.violations)
    s += std::string(validate::codeName(v.code)) + (*v.detail ? std::string("/") + v.detail : "") + " " + std::to_string(v.frame_first) +
         "-" + std::to_string(v.frame_last) + " value " + std::to_string(v.value) + (v.joint >= 0 ? " " + c.trajectory.joints[v.joint].name : "") + "; ";
  return s;
}

/// Standing still at `home` for `frames` frames at `rate_hz`.
Motion g1Standing(int frames, double rate_hz = 100) {
  Motion m(g1Robot()->layout, frames);
  const Eigen::VectorXd home = test::g1HomeRow();
  for (int k = 0; k < frames; ++k) {
    m.timestamps_ms[static_cast<size_t>(k)] = k * 1000.0 / rate_hz;
    m.frames.row(k) = home.transpose();
  }
  return m;
}

TEST(CheckDynamics, StandingStillTheFeetCarryTheWeightUnderTheCentreOfMass) {
  const validate::RobotCheck c = checkG1(g1Standing(20));
  EXPECT_TRUE(c.result.pass) << describe(c);
  ASSERT_TRUE(c.result.dynamics);
  const validate::DynamicsTrack& d = *c.result.dynamics;
  ASSERT_TRUE(d.legged);
  EXPECT_NEAR(d.mass_kg, 33.34, 0.01);
  for (int k = 0; k < 20; ++k) {
    ASSERT_TRUE(d.computed[k]);
    EXPECT_NEAR(d.F_floor_N(k, 2), d.mass_kg * 9.81, 1e-6);
    EXPECT_NEAR(d.F_floor_N.row(k).head<2>().norm(), 0, 1e-6);
    EXPECT_NEAR(d.p_floor_cop_m(k, 0), d.p_floor_com_m(k, 0), 1e-6);
    EXPECT_NEAR(d.p_floor_cop_m(k, 1), d.p_floor_com_m(k, 1), 1e-6);
    EXPECT_LT(d.residual_force_N[k], 1e-3);
    EXPECT_EQ(d.stance_feet[k], 3);
  }
  std::printf("home: CoM/CoP (%.1f, %.1f) mm, %.1f mm inside the support polygon (%zu corners), peak torque ratio %.3f (%s)\n",
              d.p_floor_cop_m(0, 0) * 1e3, d.p_floor_cop_m(0, 1) * 1e3, d.cop_inside_m[0] * 1e3, d.support_polygon_m[0].size(),
              d.peak_torque_ratio[0], c.trajectory.joints[d.peak_torque_joint[0]].name.c_str());
  for (const auto& p : d.support_polygon_m[0]) std::printf("  (%.1f, %.1f)\n", p.x() * 1e3, p.y() * 1e3);
  for (int j = 0; j < c.trajectory.jointCount(); ++j) std::printf("  %s %.3f\n", c.trajectory.joints[j].name.c_str(), d.tau(0, j));
}

struct Case {
  unsigned seed;
  double rate_hz;
};
const Case kCases[] = {{1, 100}, {2, 100}, {3, 50}, {4, 50}, {5, 100}, {6, 50}};

TEST(CheckDynamics, CleanStandingMotionsPassWithDynamics) {
  for (const Case& c : kCases) {
    const validate::RobotCheck r = checkG1(test::g1CleanMotion(c.seed, c.rate_hz));
    EXPECT_TRUE(r.result.pass) << "seed " << c.seed << ": " << describe(r);
    const validate::DynamicsTrack& d = *r.result.dynamics;
    double peak = 0, inside = INFINITY;
    for (int k = 0; k < r.trajectory.frameCount(); ++k) peak = std::max(peak, d.peak_torque_ratio[k]), inside = std::min(inside, d.cop_inside_m[k]);
    std::printf("seed %u %g Hz: peak torque ratio %.3f, CoP at least %.1f mm inside\n", c.seed, c.rate_hz, peak, inside * 1e3);
  }
}

}  // namespace
}  // namespace mmmsim

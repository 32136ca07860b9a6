#pragma once
// Small inline MuJoCo models and motions for the pre-flight checker's tests (test_check_*.cpp).
#include <mujoco/mujoco.h>

#include <cmath>
#include <functional>
#include <memory>
#include <string>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/core/motion.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/validate/run_checks.hpp"
#include "mmmsim/validate/trajectory.hpp"

namespace mmmsim::test {

/// "swing": a static torso body with a post (sphere, radius 5 cm) 0.5 m along +y at shoulder
/// height; an arm hinged about z ("yaw", ±3 rad) on the world, 0.5 m long, with a forearm
/// ("elbow", ±2 rad) 0.3 m long; a cart on a slide ("slide", ±0.5 m) far away. The arm hits
/// the post near yaw = π/2 (clear for |yaw − π/2| > 0.15 with the elbow straight); the cart
/// never touches anything. A floor plane in the world body (its contacts are not self-contacts).
inline constexpr const char* kSwingMjcf = R"(<mujoco model="swing">
  <compiler angle="radian" autolimits="true"/>
  <worldbody>
    <geom name="floor" type="plane" size="3 3 0.1"/>
    <body name="torso" pos="0 0 1">
      <geom name="post" type="sphere" pos="0 0.5 0" size="0.05"/>
      <geom name="pillar" type="box" pos="0 0 -0.5" size="0.05 0.05 0.45"/>
    </body>
    <body name="arm" pos="0 0 1">
      <joint name="yaw" type="hinge" axis="0 0 1" range="-3 3"/>
      <geom name="arm" type="capsule" fromto="0.08 0 0 0.5 0 0" size="0.02"/>
      <body name="forearm" pos="0.5 0 0">
        <joint name="elbow" type="hinge" axis="0 0 1" range="-2 2"/>
        <geom name="forearm" type="capsule" fromto="0.03 0 0 0.3 0 0" size="0.02"/>
      </body>
    </body>
    <body name="cart" pos="0 -1.5 0.5">
      <joint name="slide" type="slide" axis="1 0 0" range="-0.5 0.5"/>
      <geom name="cart" type="box" size="0.1 0.1 0.1"/>
    </body>
  </worldbody>
</mujoco>)";

/// Compiles MJCF text (sim::Model, through MuJoCo's virtual file system).
inline sim::Model compileMjcf(const std::string& xml) { return sim::Model::fromMjcf(xml, "test.xml"); }

/// The swing model's layout: yaw (rad), elbow (rad), slide (mm).
inline LayoutPtr swingLayout() {
  return hingeLayout("swing", {"yaw", "elbow", "slide"}, {JointKind::Rotation, JointKind::Rotation, JointKind::Translation});
}

/// A motion of `frames` frames at `rate_hz` whose row k is `pose(k)` (file units: rad, mm).
inline Motion makeMotion(const LayoutPtr& layout, int frames, double rate_hz,
                         const std::function<void(int, Eigen::Ref<Eigen::RowVectorXd>)>& pose) {
  Motion m(layout, frames);
  for (int k = 0; k < frames; ++k) {
    m.timestamps_ms[k] = k * 1000.0 / rate_hz;
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(layout->dof());
    pose(k, row);
    m.frames.row(k) = row;
  }
  return m;
}

/// Everything check() needs, owned in one place.
struct CheckSetup {
  sim::Model model;
  validate::Trajectory trajectory;
  validate::Limits limits;
  validate::CheckOptions options;

  CheckSetup(sim::Model m, const Motion& motion) : model(std::move(m)) {
    trajectory = validate::bindTrajectory(model, motion);
    limits = validate::limitsFromModel(*model.get(), trajectory);
  }
  const mjModel& mj() const { return *model.get(); }
  validate::CheckInput input() const { return {model.get(), &trajectory, &limits, &options}; }
  /// Runs one check alone.
  template <class C>
  validate::CheckResult runOne() const {
    std::vector<std::unique_ptr<validate::Check>> checks;
    checks.push_back(std::make_unique<C>());
    return validate::check(input(), checks);
  }
  validate::CheckResult runAll() const { return validate::check(input()); }
};

/// A gentle motion of the swing model: yaw oscillates ±0.8 rad, elbow ±0.5 rad, cart ±200 mm,
/// well inside every limit and far from the post.
inline Motion gentleSwing(int frames = 200, double rate_hz = 100) {
  return makeMotion(swingLayout(), frames, rate_hz, [&](int k, Eigen::Ref<Eigen::RowVectorXd> q) {
    const double t = k / rate_hz;
    q[0] = 0.8 * std::sin(0.5 * t);
    q[1] = 0.5 * std::sin(0.4 * t);
    q[2] = 200 * std::sin(0.3 * t);
  });
}

}  // namespace mmmsim::test

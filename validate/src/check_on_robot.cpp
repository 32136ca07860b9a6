#include "mmmsim/validate/check_on_robot.hpp"

#include "mmmsim/core/error.hpp"

namespace mmmsim::validate {

Limits robotLimitsFor(const Robot& robot, const Trajectory& trajectory, const RobotCheckSettings& settings) {
  Limits limits = robotLimits(robot, trajectory, settings.profile ? &*settings.profile : nullptr);
  if (settings.margin_overrides_profile)
    for (JointLimit& l : limits.joint) l.margin.reset();
  return limits;
}

RobotCheck checkOnRobot(std::shared_ptr<const Robot> robot, const Motion& motion, const RobotCheckSettings& settings) {
  if (!robot) throw std::invalid_argument("checkOnRobot: no robot");
  RobotCheck c;
  c.robot = std::move(robot);
  c.trajectory = bindTrajectory(c.robot->model, motion);
  c.limits = robotLimitsFor(*c.robot, c.trajectory, settings);
  c.options = settings.options;
  if (settings.start) {
    if (settings.start->frameCount() < 1) throw InputError("the start state has no frame");
    c.options.start_state = bindTrajectory(c.robot->model, *settings.start).q.row(0).transpose();
  }
  c.result = check(c.input());
  return c;
}

}  // namespace mmmsim::validate

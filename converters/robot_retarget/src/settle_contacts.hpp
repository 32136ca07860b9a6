#pragma once
// Settling a finished robot path onto its contacts (see RobotRetarget::settleContacts): every frame
// moved as little as possible (joint space) so that each stance foot stands on one point per stance
// phase, no sole sphere is below the floor and no checked pair is closer than the planned distance.
#include <Eigen/Core>
#include <vector>

#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "retarget_setup.hpp"

namespace mmmsim::converters::robot_retarget_detail {

/// x: per frame, MuJoCo units per layout column (in: the path; out: settled); `planned`: per frame,
/// the path before it was smoothed (where its stance feet stand). stance: per foot, per frame. t_s:
/// per frame. The foot targets: per stance phase the mean of the planned site positions, on the
/// floor; a swing frame keeps the nearer phase's place sideways while its site is less than
/// `hold_m` above the stance height (fading out by `free_m`), and the phase's height offset fading
/// over `ramp_s`.
SettleReport settleOnContacts(const Setup& setup, const RobotRetargetOptions& options, const std::vector<Eigen::VectorXd>& planned,
                              const std::vector<std::vector<char>>& stance, const std::vector<double>& t_s, double ramp_s, double hold_m,
                              double free_m, std::vector<Eigen::VectorXd>& x);

}  // namespace mmmsim::converters::robot_retarget_detail

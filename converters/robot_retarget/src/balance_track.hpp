#pragma once
// The robot's centre of mass and support polygon at every frame of a solved pass: what the
// balance correction plans from and what its report measures.
#include <Eigen/Core>
#include <vector>

#include "retarget_setup.hpp"
#include "support_polygon.hpp"

namespace mmmsim::converters::robot_retarget_detail {

struct BalanceTrack {
  std::vector<Eigen::Vector2d> com_xy_m;      ///< the whole robot's CoM (subtree of its root), floor plane
  std::vector<double> com_height_m;           ///< above the floor
  std::vector<SupportPolygon> support;        ///< the convex hull of the stance feet's footprints; empty in the air
  std::vector<double> com_margin_m, zmp_margin_m;  ///< inside distances (NaN without support); ZMP: cart-table
};

/// Footprint of a foot after mj_kinematics: the floor-side points of its sole geoms (capsule and
/// cylinder end centres, a box's four lowest corners, sphere centres), world x y.
void footprint(const mjModel& m, const mjData& d, const Foot& foot, std::vector<Eigen::Vector2d>& out);

/// x: per frame the solved variables (MuJoCo units); stance: per foot, per frame.
BalanceTrack trackBalance(const Setup& setup, const std::vector<Eigen::VectorXd>& x, const std::vector<std::vector<char>>& stance,
                          const std::vector<double>& t_s);

}  // namespace mmmsim::converters::robot_retarget_detail

#pragma once
// Inverse kinematics of one hmc arm (shoulder 3 + elbow 1) for a hand position, with the
// redundancy (the elbow's swivel about the shoulder–hand axis) given explicitly. Used to propose
// particles from the measured hand positions (the 2008 extension of the seed's tracker) and to
// initialise the first frame.
#include <Eigen/Core>

#include "mmmsim/tracker/hmc_body.hpp"

namespace mmmsim::tracker {

/// Swivel angle of an elbow position: 0 when the elbow lies on the side of the torso's +z (up)
/// axis relative to the shoulder–hand line, π below it (the relaxed pose), measured right-handed
/// about the shoulder→hand direction.
double swivelAngle(const Eigen::Matrix3d& R_world_torso, const Eigen::Vector3d& p_world_shoulder_m,
                   const Eigen::Vector3d& p_world_elbow_m, const Eigen::Vector3d& p_world_hand_m);

struct ArmIkResult {
  Eigen::Vector3d shoulder_xzy = Eigen::Vector3d::Zero();  ///< X'Z'Y' angles of the shoulder (rad)
  double elbow = 0;                                         ///< elbow flexion (rad)
  bool reachable = true;  ///< false when the target was out of reach (the arm then points at it)
  bool in_limits = true;  ///< false when no solution respects the limits (the least violating is returned)
};

/// Angles of side `side` (0 left, 1 right) that put the hand's distance-cue point (the skin centroid
/// on the forearm axis, HmcGeometry::p_forearm_hand_cue_m) at `p_world_target_m` with the given swivel. `current` supplies the upper-arm twist when the arm is straight and breaks ties
/// between the two Euler solutions (the one nearer to it is chosen). `point_from_elbow_m` > 0 puts
/// another point of the forearm axis, that far from the elbow, at the target instead (the hand tip).
ArmIkResult solveArmIk(const HmcGeometry& geometry, Side side, const Eigen::Matrix3d& R_world_torso,
                       const Eigen::Vector3d& p_world_shoulder_m, const Eigen::Vector3d& p_world_target_m, double swivel_rad,
                       const HmcState& current, double point_from_elbow_m = 0);

}  // namespace mmmsim::tracker

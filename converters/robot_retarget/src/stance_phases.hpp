#pragma once
// Stance phases of one MMM foot: its ankle near its standing height and slow (the MMM world: the
// floor at the motion's lowest sole point).
#include <Eigen/Core>
#include <vector>

#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"

namespace mmmsim::converters::robot_retarget_detail {

/// Per frame: 1 where the foot stands. p_world_ankle_m: per frame; standing_height_m: the ankle's
/// height when standing in the zero pose; timestamps_ms as in the motion.
std::vector<char> stancePhases(const std::vector<Eigen::Vector3d>& p_world_ankle_m, double standing_height_m,
                               const std::vector<double>& timestamps_ms, const StanceOptions& options);

}  // namespace mmmsim::converters::robot_retarget_detail

#pragma once
// Brings a motion onto a robot before it is checked or written: the one place that decides which
// converter an MMM motion goes through (f2 for ARMAR-III). The checker does not convert; its
// callers (`mmmsim check`, the scenario runner, adapt, batch, Python) call this first.
#include <string>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::converters {

/// `motion` in `robot_layout`: unchanged when it is in that layout already; an MMM motion through
/// f2 (built from `robot_description`) when the robot is ARMAR-III (armar3Layout()). Throws
/// InputError naming `robot_name` for any other layout, or an MMM motion on a robot without a
/// converter (robot_description null or not ARMAR-III's layout).
Motion motionOnRobot(const Motion& motion, const LayoutPtr& robot_layout, const models::ModelDescription* robot_description,
                     const std::string& robot_name);

}  // namespace mmmsim::converters

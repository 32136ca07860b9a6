#include "mmmsim/converters/robot_motion.hpp"

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/armar3_model.hpp"

namespace mmmsim::converters {

Motion motionOnRobot(const Motion& motion, const LayoutPtr& robot_layout, const models::ModelDescription* robot_description,
                     const std::string& robot_name) {
  if (!motion.layout) throw InputError("motion has no layout");
  if (motion.layout->name() == robot_layout->name() && motion.layout->dof() == robot_layout->dof()) return motion;
  const bool has_f2 = robot_description && robot_layout->name() == models::armar3Layout()->name();
  if (motion.layout->name() == mmmLayout()->name() && has_f2) return MmmToArmar(*robot_description).convert(motion);
  throw InputError("a motion in layout " + motion.layout->name() + " cannot be checked on robot " + robot_name +
                   (has_f2 ? " (give it in layout " + robot_layout->name() + " or mmm)" : " (give it in the robot's own layout)"));
}

}  // namespace mmmsim::converters

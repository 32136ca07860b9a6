#include "mmmsim/validate/limits.hpp"

namespace mmmsim::validate {

Limits limitsFromModel(const mjModel& model, const Trajectory& trajectory) {
  Limits limits;
  limits.joint.resize(trajectory.joints.size());
  for (size_t i = 0; i < trajectory.joints.size(); ++i) {
    const int id = trajectory.joints[i].joint_id;
    if (model.jnt_limited[id]) {
      limits.joint[i].lo = model.jnt_range[2 * id];
      limits.joint[i].hi = model.jnt_range[2 * id + 1];
    }
  }
  return limits;
}

}  // namespace mmmsim::validate

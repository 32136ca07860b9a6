#include "mmmsim/validate/trajectory.hpp"


#include "mmmsim/core/error.hpp"
#include "mmmsim/sim/qpos_map.hpp"

namespace mmmsim::validate {

Trajectory bindTrajectory(const sim::Model& model, const Motion& motion) {
  if (!motion.layout) throw InputError("motion has no joint layout");
  if (static_cast<int>(motion.timestamps_ms.size()) != motion.frameCount())
    throw InputError("motion has " + std::to_string(motion.frameCount()) + " frames but " +
                     std::to_string(motion.timestamps_ms.size()) + " timestamps");
  if (motion.dof() != motion.layout->dof())
    throw InputError("motion frames have " + std::to_string(motion.dof()) + " values, layout " + motion.layout->name() +
                     " has " + std::to_string(motion.layout->dof()));
  const sim::QposMap map(motion.layout, model);
  Trajectory t;
  for (int i = 0; i < map.size(); ++i) {
    const std::string& name = motion.layout->componentName(i);
    t.joints.push_back({name, model.jointId(name), map.qposAddress(i), map.scale(i) != 1.0});
  }
  t.timestamps_ms = motion.timestamps_ms;
  t.q.resize(motion.frameCount(), motion.dof());
  for (int j = 0; j < motion.dof(); ++j) t.q.col(j) = motion.frames.col(j) * map.scale(j);
  return t;
}

LayoutPtr layoutOfModel(const mjModel& model, const std::string& layout_name) {
  std::vector<std::string> names;
  std::vector<JointKind> kinds;
  for (int id = 0; id < model.njnt; ++id) {
    const char* name = mj_id2name(&model, mjOBJ_JOINT, id);
    if (!name || !*name) throw InputError("model joint " + std::to_string(id) + " has no name");
    const int type = model.jnt_type[id];
    if (type != mjJNT_HINGE && type != mjJNT_SLIDE)
      throw InputError(std::string("model joint '") + name + "' is a free or ball joint: a floating base needs a robot definition "
                                                    "(--robot NAME --robot-mjcf FILE, models/README.md)");
    names.emplace_back(name);
    kinds.push_back(type == mjJNT_SLIDE ? JointKind::Translation : JointKind::Rotation);
  }
  if (names.empty()) throw InputError("the model has no joints to check");
  return hingeLayout(layout_name, names, kinds);
}

}  // namespace mmmsim::validate

// score for a robot given by its definition: the generic retargeting's segment errors.
#include "mmmsim/validate/converter_score.hpp"

#include <mujoco/mujoco.h>

namespace mmmsim::validate {

ConverterScore scoreMmmToRobot(const Motion& mmm, const converters::RobotRetarget& retarget, const mjModel& robot_model,
                               const std::string& robot_name) {
  ConverterScore out;
  out.to = robot_name;
  const Motion robot = retarget.retarget(mmm);
  out.frames = robot.frameCount();
  const std::vector<std::vector<double>> errors_deg = retarget.segmentErrorsDeg(mmm, robot);
  for (size_t s = 0; s < retarget.segments().size(); ++s) {
    const converters::AlignedSegment& a = retarget.segments()[s];
    const char* body = mj_id2name(&robot_model, mjOBJ_BODY, a.robot_body);
    // exact_by_structure: false, the two skeletons differ (joint axes, limb ratios, fixed necks)
    out.segments.push_back({a.name, a.mmm_body, body ? body : "", false, errors_deg[s], summarize(errors_deg[s])});
  }
  return out;
}

}  // namespace mmmsim::validate

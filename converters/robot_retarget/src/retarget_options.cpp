// The retargeting options of a robot: defaults, then its definition's `retarget_options`.
#include <map>

#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::converters {

RobotRetargetOptions retargetOptions(const models::RobotDefinition& def) {
  RobotRetargetOptions o;
  const std::map<std::string, double*> fields{{"orientation_weight", &o.orientation_weight}, {"landmark_weight", &o.landmark_weight},
                                              {"pelvis_weight", &o.pelvis_weight},           {"contact_weight", &o.contact_weight},
                                              {"floor_weight", &o.floor_weight},             {"previous_weight", &o.previous_weight},
                                              {"limit_margin", &o.limit_margin}};
  for (const auto& [key, value] : def.retarget_options) {
    if (key == "self_collision") {
      o.self_collision = value != 0.0;
      continue;
    }
    if (key == "max_iterations") {
      o.max_iterations = static_cast<int>(value);
      continue;
    }
    const auto f = fields.find(key);
    // models::retargetOptionKeys() is the list the definition was checked against: a key here
    // without a field is a programming error, named like an input error.
    if (f == fields.end()) throw InputError(def.source + ": retarget_options: unknown key '" + key + "'");
    *f->second = value;
  }
  return o;
}

}  // namespace mmmsim::converters

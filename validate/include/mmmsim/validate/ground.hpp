#pragma once
// What the ground checks (GROUND_PENETRATION, FLOATING, FOOT_SKATING) need to know about a legged
// robot, resolved to MuJoCo ids of its compiled model: the floor plane, the feet (site and
// collision geoms) and the robot geoms that must stay above the floor. Built from a robot
// definition (models/robot_definition.hpp); absent for robots without feet and floor (ARMAR-III),
// which then get none of these checks.
#include <mujoco/mujoco.h>

#include <string>
#include <vector>

#include "mmmsim/models/robot_definition.hpp"

namespace mmmsim::validate {

struct GroundFoot {
  std::string name;        ///< "left", "right", …
  int site = -1;           ///< its slip is this site's motion along the floor
  std::vector<int> geoms;  ///< its height is the lowest point of these geoms above the floor
};

struct GroundSetup {
  int floor_geom = -1;            ///< a plane of the world body
  std::vector<GroundFoot> feet;   ///< at least one
  std::vector<int> robot_geoms;   ///< every geom of a moving body that can collide (contype/conaffinity or a <pair>)
  models::GroundThresholds thresholds;
  models::DynamicsThresholds dynamics;  ///< BALANCE's (check --dynamics), from the definition
};

/// Resolves the definition's floor, feet and thresholds against `model`. Throws InputError
/// ("<definition>: …") for a name the model lacks, a floor that is not a plane of the world body,
/// or a foot geom that is not on a moving body.
GroundSetup groundSetupFor(const mjModel& model, const models::RobotDefinition& definition);

}  // namespace mmmsim::validate

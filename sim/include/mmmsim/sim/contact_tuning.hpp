#pragma once
// How a private model copy is tuned for distance queries between its own geoms (the checker's
// collision probe and adapt's collision constraint use the same tuning, so both see the same
// pairs at the same distances): contacts on, every geom and pair margin raised to `margin_m`
// (MuJoCo reports only pairs closer than their margin), the contact list sized for every pair,
// no constraint rows and a stack for the broad and narrow phase only. Use with sim::ModelCopy.
#include <mujoco/mujoco.h>

namespace mmmsim::sim {

void tuneForContactQueries(mjModel& m, double margin_m);

/// True for a contact between two geoms of moving bodies (not the world: floor, scenery).
inline bool isSelfContact(const mjModel& m, const mjContact& c) { return m.geom_bodyid[c.geom1] != 0 && m.geom_bodyid[c.geom2] != 0; }

}  // namespace mmmsim::sim

#pragma once
// Joint ranges of a layout taken from a model description (by MJCF joint name), as used to choose
// between equivalent solutions.
#include <vector>

#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/converters/solution_choice.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::converters {

/// One range per layout component: the limited hinge's [lo, hi]; unlimited for slides, unlimited
/// hinges and translations. Throws std::invalid_argument naming a component the model lacks.
std::vector<AngleRange> layoutRanges(const JointLayout& layout, const models::ModelDescription& description);

/// Ranges for the MMM → HMC projection: the MMM shoulder limits (LS, RS) of `mmm`; base rotation
/// and elbows unlimited.
HmcRanges hmcProjectionRanges(const models::ModelDescription& mmm);

}  // namespace mmmsim::converters

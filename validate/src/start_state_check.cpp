#include "mmmsim/validate/start_state_check.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace mmmsim::validate {

void StartStateCheck::run(const CheckInput& in, ViolationLog& log) const {
  if (!in.options->start_state) return;
  const Trajectory& t = *in.trajectory;
  const Eigen::VectorXd& start = *in.options->start_state;
  if (start.size() != t.jointCount())
    throw std::invalid_argument("start state has " + std::to_string(start.size()) + " values, the trajectory " +
                                std::to_string(t.jointCount()) + " joints");
  if (t.frameCount() == 0) return;
  const double tolerance = in.options->start_tolerance_rad;
  for (int j = 0; j < t.jointCount(); ++j) {
    const double diff = std::abs(t.q(0, j) - start[j]);
    // A non-finite start state or first frame can never be within the tolerance.
    if (diff <= tolerance) continue;
    const JointBinding& b = t.joints[j];
    Violation v;
    v.code = ReasonCode::StartState;
    v.joint = j;
    v.value = b.toFileUnits(diff);
    v.limit = b.toFileUnits(tolerance);
    v.excess = std::isfinite(diff) ? v.value - v.limit : 0;
    log.add(v);
  }
}

}  // namespace mmmsim::validate

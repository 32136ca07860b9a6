#pragma once
// Collects violations from the checks and merges consecutive findings about the same subject
// (same code, joint or geom pair, detail) into one with frame_first/frame_last and the worst
// value. A finding merges when its range overlaps or touches the open one (first ≤ last + 1).
// Checks must report each subject's findings in non-decreasing frame order.
#include <vector>

#include "mmmsim/validate/violation.hpp"

namespace mmmsim::validate {

class ViolationLog {
 public:
  /// Adds one finding; no heap allocation unless a new subject opens.
  void add(const Violation& v);
  /// Number of kinematic states a check evaluated (frames plus sub-sampled states).
  void countStates(long long n) { checked_states_ += n; }
  long long checkedStates() const { return checked_states_; }
  /// All merged violations, sorted by frame_first, then code, joint, geoms. Closes the log.
  std::vector<Violation> finish();

 private:
  std::vector<Violation> open_, closed_;
  long long checked_states_ = 0;
};

}  // namespace mmmsim::validate

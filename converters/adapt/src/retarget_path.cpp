// Stage 2 over a whole path (see constrained_retarget.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mmmsim/converters/adapt/constrained_retarget.hpp"

namespace mmmsim::adapt {

FrameMatrix retargetPath(ConstrainedRetarget& retarget, const FrameMatrix& q_ref, const std::vector<double>& buffer_m,
                         const std::vector<char>& force, RetargetPathReport* report) {
  const int frames = static_cast<int>(q_ref.rows()), n = retarget.variables();
  if (q_ref.cols() != n) throw std::invalid_argument("retargetPath: the path has " + std::to_string(q_ref.cols()) + " columns, the robot " + std::to_string(n));
  if (static_cast<int>(buffer_m.size()) != frames || static_cast<int>(force.size()) != frames)
    throw std::invalid_argument("retargetPath: one buffer and one force flag per frame");
  RetargetPathReport r;
  r.frames = frames;
  r.solved.assign(static_cast<size_t>(frames), 0);
  r.min_distance_in_m = r.min_distance_out_m = std::numeric_limits<double>::infinity();
  FrameMatrix out = q_ref;
  Eigen::VectorXd ref(n), q(n), previous(n), previous_ref(n);
  for (int k = 0; k < frames; ++k) {
    ref = q_ref.row(k).transpose();
    const double d_in = retarget.minDistance(ref);
    r.min_distance_in_m = std::min(r.min_distance_in_m, d_in);
    const bool keep = !force[static_cast<size_t>(k)] && retarget.feasible(ref, buffer_m[static_cast<size_t>(k)]);
    if (!keep) {
      q = ref;
      if (k > 0) q += previous - previous_ref;  // carry the last correction over: a warm start
      const FrameOutcome o = retarget.solveFrame(ref, k > 0 ? &previous : nullptr, buffer_m[static_cast<size_t>(k)], q);
      out.row(k) = q.transpose();
      r.solved[static_cast<size_t>(k)] = 1;
      ++r.frames_solved;
      r.iterations += o.iterations;
      if (!o.feasible) {
        ++r.frames_infeasible;
        r.infeasible_frames.push_back(k);
      }
      r.min_distance_out_m = std::min(r.min_distance_out_m, o.min_distance_m);
    } else {
      r.min_distance_out_m = std::min(r.min_distance_out_m, d_in);
    }
    previous = out.row(k).transpose();
    previous_ref = ref;
  }
  if (report) *report = std::move(r);
  return out;
}

}  // namespace mmmsim::adapt

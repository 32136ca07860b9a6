// Stage 2 over a whole path (see constrained_retarget.hpp).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "mmmsim/converters/adapt/constrained_retarget.hpp"

namespace mmmsim::adapt {
namespace {

// A frame whose solution moves some joint this much more than its target moved [rad or m] left
// the branch of the previous frame (the penalty pushed it out of an obstacle on the other side);
// so does one whose straight path from the previous frame is not clear. Such a frame is solved
// again by continuation.
constexpr double kBranchJump = 0.05;
constexpr double kSegmentStep = 0.02;  // sub-sampling of the straight path between frames, as the checker's
constexpr int kMaxContinuationSteps = 24;

/// Largest joint change beyond what the targets changed.
double excessStep(const Eigen::VectorXd& q, const Eigen::VectorXd& previous, const Eigen::VectorXd& ref, const Eigen::VectorXd& previous_ref) {
  return ((q - previous).cwiseAbs() - (ref - previous_ref).cwiseAbs()).maxCoeff();
}

/// True when every sub-sampled state strictly between a and b keeps `clear_m`.
bool segmentClear(ConstrainedRetarget& r, const Eigen::VectorXd& a, const Eigen::VectorXd& b, double clear_m, Eigen::VectorXd& scratch) {
  const int steps = static_cast<int>(std::ceil((b - a).cwiseAbs().maxCoeff() / kSegmentStep));
  for (int i = 1; i < steps; ++i) {
    scratch = a + (b - a) * (static_cast<double>(i) / steps);
    if (r.minDistance(scratch) < clear_m) return false;
  }
  return true;
}

}  // namespace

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
  Eigen::VectorXd ref(n), q(n), previous(n), previous_ref(n), sub_ref(n), sub_previous(n), scratch(n);
  const double clearance = retarget.options().clearance_m;
  for (int k = 0; k < frames; ++k) {
    const double buffer = buffer_m[static_cast<size_t>(k)];
    ref = q_ref.row(k).transpose();
    const double d_in = retarget.minDistance(ref);
    r.min_distance_in_m = std::min(r.min_distance_in_m, d_in);
    // Feasible with the buffer (what feasible() tests), from the distance just measured.
    const bool keep = !force[static_cast<size_t>(k)] && retarget.inBounds(ref) && d_in >= clearance + buffer;
    q = ref;
    FrameOutcome o;
    o.min_distance_m = d_in;
    o.feasible = true;
    if (!keep) {
      if (k > 0) q += previous - previous_ref;  // carry the last correction over: a warm start
      const bool run_continues = k > 0 && r.solved[static_cast<size_t>(k - 1)];
      o = retarget.solveFrame(ref, run_continues ? &previous : nullptr, buffer, q);
    }
    // Stay on the previous frame's branch: follow the targets from the previous frame in small
    // steps, each solve starting from the last.
    // A frame kept as f2 gives it is solved again only for safety (the straight path from the
    // previous output frame is not clear); a solved one also when it jumped.
    const bool left_branch = k > 0 && r.solved[static_cast<size_t>(k - 1)] &&
                             ((!keep && excessStep(q, previous, ref, previous_ref) > kBranchJump) ||
                              !segmentClear(retarget, previous, q, clearance + 0.5 * buffer, scratch));
    if (left_branch) {
      const int steps = std::clamp(static_cast<int>(std::ceil((q - previous).cwiseAbs().maxCoeff() / kSegmentStep)), 2, kMaxContinuationSteps);
      Eigen::VectorXd follow = previous;
      FrameOutcome step_outcome;
      int iterations = 0;
      for (int i = 1; i <= steps; ++i) {
        sub_ref = previous_ref + (ref - previous_ref) * (static_cast<double>(i) / steps);
        sub_previous = follow;
        step_outcome = retarget.solveFrame(sub_ref, &sub_previous, buffer, follow);
        iterations += step_outcome.iterations;
      }
      step_outcome.iterations = iterations;
      if (step_outcome.feasible || !o.feasible) q = follow, o = step_outcome;
    }
    if (!keep || left_branch) {
      out.row(k) = q.transpose();
      r.solved[static_cast<size_t>(k)] = 1;
      if (keep) r.continuity_frames.push_back(k);
      ++r.frames_solved;
      r.iterations += o.iterations;
      if (!o.feasible) {
        ++r.frames_infeasible;
        r.infeasible_frames.push_back(k);
      }
    }
    r.min_distance_out_m = std::min(r.min_distance_out_m, o.min_distance_m);
    previous = out.row(k).transpose();
    previous_ref = ref;
  }
  if (report) *report = std::move(r);
  return out;
}

}  // namespace mmmsim::adapt

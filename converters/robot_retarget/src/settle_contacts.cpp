// Settling a robot path onto its contacts (settle_contacts.hpp). The per-frame problem is the
// retargeting's own (FrameProblem) with the frame's own segment orientations as targets and no
// position targets but the feet: what remains is the feet, the floor, the self-distance and the
// pull towards the frame as it was.
#include "settle_contacts.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

#include "frame_problem.hpp"

namespace mmmsim::converters::robot_retarget_detail {
namespace {

using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

// The pull back to the frame as it was, per rad² for the joints and per m² / rad² for the floating
// base. The base is held as firmly as a foot (w_c): it carries the CoM the balance planned, and with
// base and legs equally cheap the solves traded one for the other from frame to frame (the base
// jumping 10 mm between frames, torques 4× those of the unsettled path). Against w_c = 1e4 per m²
// a foot target is then met to a fraction of a millimetre by the legs.
constexpr double kJointContinuityWeight = 1.0;
constexpr double kBaseTranslationContinuityWeight = 1e4;
constexpr double kBaseRotationContinuityWeight = 1e2;

/// 3u² − 2u³: the share of a phase's offset a frame `u` of the ramp away keeps (1 at the phase, 0 at
/// the ramp's end, no velocity step at either).
double fade(double u) {
  const double v = std::clamp(1.0 - u, 0.0, 1.0);
  return v * v * (3.0 - 2.0 * v);
}

}  // namespace

SettleReport settleOnContacts(const Setup& s, const RobotRetargetOptions& options, const std::vector<Eigen::VectorXd>& planned,
                              const std::vector<std::vector<char>>& stance, const std::vector<double>& t_s, double ramp_s, double hold_m,
                              double free_m, std::vector<Eigen::VectorXd>& x) {
  RobotRetargetOptions o = options;
  o.landmark_weight = 0, o.pelvis_weight = 0;  // positions: held by the continuity and the feet
  o.previous_weight = kJointContinuityWeight;
  FrameProblem problem(s, o);
  Eigen::VectorXd continuity = Eigen::VectorXd::Constant(s.layout->dof(), kJointContinuityWeight);
  for (int c : {s.base_x, s.base_y, s.base_z})
    if (c >= 0) continuity[c] = kBaseTranslationContinuityWeight;
  for (const char* name : {"base_yaw", "base_pitch", "base_roll"})
    if (const int c = s.layout->componentIndex(name); c >= 0) continuity[c] = kBaseRotationContinuityWeight;
  problem.setContinuityWeights(continuity);
  const size_t frames = x.size(), feet = s.feet.size();
  SettleReport report;

  // The foot sites of the path and of the plan it was smoothed from.
  std::vector<std::vector<Vector3d>> site(feet, std::vector<Vector3d>(frames)), site_planned = site;
  for (size_t k = 0; k < frames; ++k) {
    problem.pose(x[k]);
    for (size_t f = 0; f < feet; ++f) site[f][k] = robotPoint(problem.data(), s.feet[f].robot);
    problem.pose(planned[k]);
    for (size_t f = 0; f < feet; ++f) site_planned[f][k] = robotPoint(problem.data(), s.feet[f].robot);
  }

  // Targets: a stance frame its phase's point (where the plan put the foot, on the floor). A swing
  // frame the nearer phase's point sideways while the foot is low (below `hold_m` fully, fading out
  // by `free_m`: the low-pass spreads a swing's first and last sideways motion into the frames next
  // to the floor, which FOOT_SKATING reads as a sliding stance foot), and its own height shifted by
  // the phase's height offset fading over the ramp (no step where the target switches on or off).
  std::vector<std::vector<std::optional<Vector3d>>> target(feet, std::vector<std::optional<Vector3d>>(frames));
  for (size_t f = 0; f < feet; ++f) {
    struct Phase { size_t a, b; Vector3d pin; };
    std::vector<Phase> phases;
    for (size_t a = 0; a < frames;) {
      if (f >= stance.size() || a >= stance[f].size() || !stance[f][a]) { ++a; continue; }
      size_t b = a;
      while (b + 1 < frames && b + 1 < stance[f].size() && stance[f][b + 1]) ++b;
      Vector3d pin = Vector3d::Zero();
      for (size_t k = a; k <= b; ++k) pin += site_planned[f][k];
      pin /= static_cast<double>(b - a + 1);
      pin.z() = s.floor_z_m + s.feet[f].site_height_m;
      for (size_t k = a; k <= b; ++k) target[f][k] = pin;
      phases.push_back({a, b, pin});
      a = b + 1;
    }
    report.stance_phases += static_cast<int>(phases.size());
    size_t next = 0;  // the first phase starting after k
    for (size_t k = 0; k < frames; ++k) {
      while (next < phases.size() && phases[next].a <= k) ++next;
      if (target[f][k]) continue;
      const Phase* before = next > 0 ? &phases[next - 1] : nullptr;
      const Phase* after = next < phases.size() ? &phases[next] : nullptr;
      if (!before && !after) break;
      const double dt_before = before ? t_s[k] - t_s[before->b] : INFINITY, dt_after = after ? t_s[after->a] - t_s[k] : INFINITY;
      const Phase& near = dt_before <= dt_after ? *before : *after;
      const size_t boundary = dt_before <= dt_after ? near.b : near.a;
      const double time_share = ramp_s > 0 ? fade(std::min(dt_before, dt_after) / ramp_s) : 0.0;
      const double height_m = site[f][k].z() - near.pin.z();
      const double hold_share = fade(std::clamp((height_m - hold_m) / std::max(1e-9, free_m - hold_m), 0.0, 1.0));
      if (time_share <= 0 && hold_share <= 0) continue;
      Vector3d q = site[f][k];
      q.head<2>() += hold_share * (near.pin.head<2>() - q.head<2>());
      q.z() += time_share * (near.pin.z() - site[f][boundary].z());
      target[f][k] = q;
    }
  }

  // Per frame: the segments keep the orientations the path gives them (a stance foot flat on the
  // floor), the feet go to their targets.
  std::vector<int> foot_segment;
  for (const Foot& f : s.feet) foot_segment.push_back(f.landmark >= 0 ? s.landmarks[static_cast<size_t>(f.landmark)].segment : -1);
  FrameTargets t;
  t.v_rw_landmark.assign(s.landmarks.size(), Vector3d::Zero());  // weight 0
  t.R_rw_segment.resize(s.segments.size());
  std::vector<std::optional<Vector3d>> pins(feet);
  const Eigen::Index skip = s.base_z >= 0 ? 6 : 0;  // the floating base's six columns come first
  for (size_t k = 0; k < frames; ++k) {
    problem.pose(x[k]);
    for (size_t j = 0; j < s.segments.size(); ++j)
      t.R_rw_segment[j] = Eigen::Map<const RowMat3>(problem.data().xmat + 9 * s.segments[j].robot_body);
    for (size_t f = 0; f < feet; ++f) {
      pins[f] = target[f][k];
      if (f < stance.size() && k < stance[f].size() && stance[f][k] && foot_segment[f] >= 0)
        t.R_rw_segment[static_cast<size_t>(foot_segment[f])] = flatOnFloor(s, foot_segment[f], t.R_rw_segment[static_cast<size_t>(foot_segment[f])]);
    }
    const Eigen::VectorXd as_was = x[k];
    const solve::LmResult r = problem.solve(t, pins, as_was, x[k], options.max_iterations);
    report.frames_not_converged += !r.converged;
    const Eigen::Index hinges = x[k].size() - skip;
    if (hinges > 0) report.largest_hinge_change_rad = std::max(report.largest_hinge_change_rad, (x[k] - as_was).tail(hinges).cwiseAbs().maxCoeff());
    problem.pose(x[k]);
    for (size_t f = 0; f < feet; ++f)
      report.largest_foot_move_mm = std::max(report.largest_foot_move_mm, 1e3 * (robotPoint(problem.data(), s.feet[f].robot) - site[f][k]).norm());
  }
  return report;
}

}  // namespace mmmsim::converters::robot_retarget_detail

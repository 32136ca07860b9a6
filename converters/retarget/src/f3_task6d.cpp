// f3: task space 6D → MMM arm (see f3_task6d.hpp for the method).
#include "mmmsim/converters/f3_task6d.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mmmsim/converters/layout_ranges.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/models/forward_kinematics.hpp"

namespace mmmsim::converters {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Chooses among the two solutions of an Euler decomposition by the ranges, then continuity.
Vector3d choose(const EulerSolutions& s, const std::array<AngleRange, 3>& r, const double* previous) {
  std::array<Vector3d, 2> c = s.solution;
  Vector3d prev;
  if (previous) prev = Vector3d(previous[0], previous[1], previous[2]);
  const BranchChoice choice = chooseBranch<3>(c, r, previous ? &prev : nullptr);
  return c[choice.index];
}

// A unit vector ⊥ the unit `axis` from the first hint not (nearly) parallel to it. Two
// perpendicular fallbacks guarantee a result.
Vector3d perpendicularFrom(const Vector3d& axis, const Vector3d& hint, const Vector3d& fallback1, const Vector3d& fallback2) {
  for (const Vector3d* h : {&hint, &fallback1, &fallback2}) {
    const Vector3d v = *h - h->dot(axis) * axis;
    if (v.norm() > 1e-6 * std::max(1.0, h->norm())) return v.normalized();
  }
  return (fallback1 - fallback1.dot(axis) * axis).normalized();
}

}  // namespace

ArmIk::ArmIk(int side, ArmLengths lengths, std::array<AngleRange, 7> ranges, const SoechtingFlandersTable& table)
    : side_(side), lengths_(lengths), ranges_(ranges), table_(table) {
  if (side != 0 && side != 1) throw std::invalid_argument("ArmIk: side must be 0 (left) or 1 (right)");
  if (!(lengths.upper_arm_mm > 0 && lengths.forearm_mm > 0)) throw std::invalid_argument("ArmIk: segment lengths must be positive");
  const double a = lengths.upper_arm_mm, b = lengths.forearm_mm;
  const double max_flexion = std::isfinite(ranges_[3].hi) ? std::min(ranges_[3].hi, M_PI) : M_PI;
  min_reach_mm_ = std::sqrt(std::max(0.0, a * a + b * b + 2 * a * b * std::cos(max_flexion)));
}

void ArmIk::forward(const ArmBase& base, const ArmAngles& q, Vector3d& p_wrist, Matrix3d& R_hand, Vector3d* p_elbow) const {
  const Matrix3d R_world_ua = base.R_world_clavicle * composeEuler(kXZY, Vector3d(q[0], q[1], q[2]));
  const Vector3d elbow = base.p_world_shoulder_mm + R_world_ua * Vector3d(0, 0, -lengths_.upper_arm_mm);
  const Matrix3d R_world_fa = R_world_ua * Rx(q[3]) * Rz(q[4]);
  p_wrist = elbow + R_world_fa * Vector3d(0, 0, -lengths_.forearm_mm);
  R_hand = R_world_fa * Rx(q[5]) * Ry(q[6]);
  if (p_elbow) *p_elbow = elbow;
}

ArmAngles ArmIk::solve(const ArmBase& base, const Vector3d& p_world_wrist_mm, const Matrix3d& R_world_hand, const ArmAngles* previous,
                       F3FrameReport& report) const {
  const double a = lengths_.upper_arm_mm, b = lengths_.forearm_mm;
  const Vector3d& p_s = base.p_world_shoulder_mm;
  const Vector3d down = base.R_world_torso * Vector3d(0, 0, -1);
  const Vector3d lateral = base.R_world_torso * Vector3d(side_ == 0 ? -1.0 : 1.0, 0, 0);
  report = F3FrameReport{};

  // (1) Reach: elbow flexion from the shoulder–wrist distance.
  const Vector3d to_wrist = p_world_wrist_mm - p_s;
  const double d_target = to_wrist.norm();
  const Vector3d n = d_target > 1e-9 ? Vector3d(to_wrist / d_target) : down;
  const double d = std::clamp(d_target, min_reach_mm_, maxReach_mm());
  report.reachable = d_target >= min_reach_mm_ - 1e-9 && d_target <= maxReach_mm() + 1e-9;
  const Vector3d wrist = p_s + d * n;
  const double cos_interior = std::clamp((a * a + b * b - d * d) / (2 * a * b), -1.0, 1.0);
  const double flexion = M_PI - std::acos(cos_interior);

  // (2) Elbow circle about the shoulder–wrist line; the point nearest the S–F prediction.
  const double cos_at_shoulder = std::clamp((a * a + d * d - b * b) / (2 * a * d), -1.0, 1.0);
  const Vector3d centre = p_s + a * cos_at_shoulder * n;
  const double radius = a * std::sqrt(std::max(0.0, 1.0 - cos_at_shoulder * cos_at_shoulder));
  report.prediction = predictArmPosture(base.R_world_torso.transpose() * to_wrist, side_, table_);
  report.p_world_elbow_predicted_mm = p_s + a * (base.R_world_torso * report.prediction.upperarm_dir);
  const Vector3d toward = perpendicularFrom(n, report.p_world_elbow_predicted_mm - centre, down, lateral);
  const Vector3d elbow = centre + radius * toward;

  // (3) Upper-arm frame: z along the upper arm (towards the shoulder), y the forearm's part ⊥ it.
  const Vector3d d_u = (elbow - p_s).normalized();
  const Vector3d d_f = (wrist - elbow).normalized();
  const Vector3d z = -d_u;
  // Straight arm: the flexion axis is free; y then follows the clavicle's y (or z).
  const Vector3d y = perpendicularFrom(z, d_f - d_f.dot(d_u) * d_u, base.R_world_clavicle * Vector3d(0, 1, 0),
                                       base.R_world_clavicle * Vector3d(0, 0, 1));
  Matrix3d R_world_ua;
  R_world_ua.col(0) = y.cross(z);
  R_world_ua.col(1) = y;
  R_world_ua.col(2) = z;
  const double* prev = previous ? previous->data() : nullptr;
  const Vector3d s = choose(decomposeEuler(kXZY, base.R_world_clavicle.transpose() * R_world_ua), {ranges_[0], ranges_[1], ranges_[2]}, prev);

  // (4) Forearm roll and wrist: Rz(βE)·Rx(αW)·Ry(γW) = (R_ua·Rx(αE))ᵀ·R_hand, exact.
  const Matrix3d R_world_flexed = base.R_world_clavicle * composeEuler(kXZY, s) * Rx(flexion);
  const Vector3d h = choose(decomposeEuler(kZXY, R_world_flexed.transpose() * R_world_hand), {ranges_[4], ranges_[5], ranges_[6]},
                            prev ? prev + 4 : nullptr);
  const ArmAngles q{s[0], s[1], s[2], flexion, h[0], h[1], h[2]};

  // Residuals by forward kinematics.
  Vector3d p_fk;
  Matrix3d R_fk;
  forward(base, q, p_fk, R_fk, &report.p_world_elbow_mm);
  report.position_error_mm = (p_fk - p_world_wrist_mm).norm();
  report.orientation_error_rad = rotationDistance(R_fk, R_world_hand);
  for (int k = 0; k < 7; ++k)
    if (rangeViolation(q[static_cast<size_t>(k)], ranges_[static_cast<size_t>(k)]) > 0) report.outside_human_limits = true;
  return q;
}

const LayoutPtr& task6dLayout() {
  static const LayoutPtr layout =
      hingeLayout("task6d", {"x", "y", "z", "alpha", "beta", "gamma"},
                  {JointKind::Translation, JointKind::Translation, JointKind::Translation, JointKind::Rotation, JointKind::Rotation,
                   JointKind::Rotation});
  return layout;
}

Motion taskToMmm(const Motion& task, const Motion* torso, const models::ModelDescription& mmm, const F3Options& options,
                 std::vector<F3FrameReport>* reports) {
  if (!task.layout || task.layout->name() != task6dLayout()->name()) throw std::invalid_argument("taskToMmm: the motion is not in the task6d layout");
  if (torso && (torso->layout->name() != mmmLayout()->name()))
    throw std::invalid_argument("taskToMmm: the torso motion is not in the mmm layout");
  if (torso && torso->frameCount() != 1 && torso->frameCount() != task.frameCount())
    throw InputError("the torso motion has " + std::to_string(torso->frameCount()) + " frames; it needs 1 or " +
                     std::to_string(task.frameCount()) + " (one per task-space frame)");
  const JointLayout& L = *mmmLayout();
  const std::string S = options.side == 0 ? "L" : "R";
  const int s_at = L.at(S + "S").offset, e_at = L.at(S + "E").offset, w_at = L.at(S + "W").offset;

  // Geometry and limits from the description.
  std::vector<int> qpos_of(static_cast<size_t>(L.dof()));
  for (int i = 0; i < L.dof(); ++i) qpos_of[static_cast<size_t>(i)] = mmm.jointIndex(L.componentName(i));
  const int b_s = mmm.bodyIndex(S + "S"), b_e = mmm.bodyIndex(S + "E"), b_w = mmm.bodyIndex(S + "W");
  const int b_sc = mmm.bodyIndex(S + "SC"), b_bt = mmm.bodyIndex("BT");
  Eigen::VectorXd qpos = Eigen::VectorXd::Zero(mmm.dof());
  std::vector<models::Pose> poses;
  models::forwardKinematics(mmm, qpos, poses);
  const ArmLengths lengths{(poses[static_cast<size_t>(b_e)].p_m - poses[static_cast<size_t>(b_s)].p_m).norm() * 1000.0,
                           (poses[static_cast<size_t>(b_w)].p_m - poses[static_cast<size_t>(b_e)].p_m).norm() * 1000.0};
  const double standing_root_mm = -models::siteWorldPosition(mmm, poses, "score_LSole").z() * 1000.0;
  const std::vector<AngleRange> r = layoutRanges(L, mmm);
  const std::array<AngleRange, 7> ranges{r[static_cast<size_t>(s_at)],     r[static_cast<size_t>(s_at + 1)], r[static_cast<size_t>(s_at + 2)],
                                         r[static_cast<size_t>(e_at)],     r[static_cast<size_t>(e_at + 1)], r[static_cast<size_t>(w_at)],
                                         r[static_cast<size_t>(w_at + 1)]};
  const ArmIk ik(options.side, lengths, ranges, options.table);

  Motion out(mmmLayout(), task.frameCount());
  out.timestamps_ms = task.timestamps_ms;
  if (reports) reports->assign(static_cast<size_t>(task.frameCount()), F3FrameReport{});
  ArmAngles prev{};
  for (int f = 0; f < task.frameCount(); ++f) {
    auto row = out.frames.row(f);
    if (torso)
      row = torso->frames.row(torso->frameCount() == 1 ? 0 : f);
    else
      row[2] = standing_root_mm;
    for (int i = 0; i < L.dof(); ++i)
      qpos[qpos_of[static_cast<size_t>(i)]] = row[i] * (L.componentKind(i) == JointKind::Translation ? 1e-3 : 1.0);
    models::forwardKinematics(mmm, qpos, poses);
    const ArmBase base{poses[static_cast<size_t>(b_s)].p_m * 1000.0, poses[static_cast<size_t>(b_sc)].R, poses[static_cast<size_t>(b_bt)].R};
    const auto t = task.frames.row(f);
    const Eigen::Vector3d p_target(t[0], t[1], t[2]);
    const Eigen::Matrix3d R_target = composeEuler(options.euler, Eigen::Vector3d(t[3], t[4], t[5]));
    F3FrameReport report;
    const ArmAngles q = ik.solve(base, p_target, R_target, f > 0 ? &prev : nullptr, report);
    for (int k = 0; k < 3; ++k) row[s_at + k] = q[static_cast<size_t>(k)];
    row[e_at] = q[3], row[e_at + 1] = q[4], row[w_at] = q[5], row[w_at + 1] = q[6];
    prev = q;
    if (reports) (*reports)[static_cast<size_t>(f)] = report;
  }
  return out;
}

}  // namespace mmmsim::converters

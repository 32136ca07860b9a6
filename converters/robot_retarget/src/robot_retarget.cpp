// Generic retargeting MMM → robot over a motion (see robot_retarget.hpp): targets from the MMM's
// forward kinematics, stance phases, then frame by frame the LM warm-started from the previous frame.
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"

#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include "frame_problem.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "stance_phases.hpp"

namespace mmmsim::converters {

using namespace robot_retarget_detail;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

constexpr int kFirstFrameIterationFactor = 10;

/// The robot row the MMM zero pose maps to: the options' row, else the definition's
/// retarget_reference (file units: mm for slides, rad for hinges), else empty (the zero pose).
Eigen::VectorXd referenceRow(const LayoutPtr& layout, const models::RobotDefinition& def, const RobotRetargetOptions& o) {
  if (o.reference_row.size() || def.retarget_reference.empty()) return o.reference_row;
  Eigen::VectorXd row = Eigen::VectorXd::Zero(layout->dof());
  for (const auto& [joint, value] : def.retarget_reference) {
    const int c = layout->componentIndex(joint);
    if (c < 0) throw InputError(def.source + ": retarget_reference.joints: the robot has no joint '" + joint + "'");
    row[c] = value;
  }
  return row;
}

struct RobotRetarget::Impl {
  Impl(const sim::Model& robot, const LayoutPtr& layout, const models::RobotDefinition& def, double height_m, const RobotRetargetOptions& o)
      : model(robot), mmm(height_m), setup(buildSetup(model, layout, def, mmm, referenceRow(layout, def, o), o.limit_margin)), options(o) {}
  sim::Model model;  // shares the compiled model; setup points at this copy
  MmmPoser mmm;
  Setup setup;
  RobotRetargetOptions options;

  /// The MMM motion's floor: its lowest sole point over all frames. Captures stand on z = 0 within
  /// a few cm; keyframed scenarios leave the root at the origin (soles 0.93 m below it).
  double mmmFloor(MmmPoser& p, const Motion& mmm) const {
    if (setup.feet.empty()) return 0.0;
    double lowest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < mmm.frameCount(); ++k) {
      p.pose(mmm.frames.row(k));
      for (const Foot& f : setup.feet) lowest = std::min(lowest, p.p_world_m(f.mmm_sole).z());
    }
    return std::isfinite(lowest) ? lowest : 0.0;
  }

  /// The targets of one MMM frame (poser already posed); mmm_floor_z_m: the motion's floor.
  void targets(const MmmPoser& p, double mmm_floor_z_m, FrameTargets& t) const {
    const Matrix3d& A = setup.R_robot_mmm;
    t.R_rw_segment.resize(setup.segments.size());
    for (size_t k = 0; k < setup.segments.size(); ++k)
      t.R_rw_segment[k] = A * p.R_world_body(setup.segment_mmm[k].body) * setup.segments[k].C;
    t.v_rw_landmark.resize(setup.landmarks.size());
    for (size_t k = 0; k < setup.landmarks.size(); ++k) {
      const Landmark& L = setup.landmarks[k];
      const Vector3d v = L.ratio * (p.p_world_m(L.mmm) - p.p_world_m(L.mmm_root)) + p.R_world_body(L.mmm.body) * L.d_seg_m;
      t.v_rw_landmark[k] = A * v;
    }
    // The hip centre scaled by the leg ratio about the standing pose: standing maps to standing.
    // Without a floating base there is no standing height: the MMM's world origin maps to the
    // pelvis's reference position (ARMAR-III's platform follows the root horizontally).
    const Vector3d p_root = p.p_world_m(setup.mmm_root);
    if (setup.base_z < 0) {
      t.p_rw_pelvis = setup.p_rw_pelvis_ref + setup.leg_ratio * (A * p_root);
      return;
    }
    Vector3d horizontal = A * Vector3d(p_root.x(), p_root.y(), 0.0) * setup.leg_ratio;
    horizontal.z() = 0;
    t.p_rw_pelvis = horizontal + Vector3d(0, 0, setup.robot_standing_base_z_m + setup.leg_ratio * (p_root.z() - mmm_floor_z_m - p.standingRootHeight_m()));
  }
};

RobotRetarget::RobotRetarget(const sim::Model& robot, LayoutPtr layout, const models::RobotDefinition& definition, double mmm_height_m,
                             RobotRetargetOptions options)
    : impl_(std::make_unique<Impl>(robot, layout, definition, mmm_height_m, options)) {}
RobotRetarget::~RobotRetarget() = default;

const std::vector<AlignedSegment>& RobotRetarget::segments() const { return impl_->setup.segments; }

Eigen::VectorXd RobotRetarget::zeroPoseRow() const {
  const Setup& s = impl_->setup;
  Eigen::VectorXd row = s.zero_row_qpos;
  for (Eigen::Index i = 0; i < row.size(); ++i) row[i] /= s.scale[static_cast<size_t>(i)];
  return row;
}

std::vector<std::pair<std::string, double>> RobotRetarget::limbRatios() const {
  std::vector<std::pair<std::string, double>> r{{"pelvis_height", impl_->setup.leg_ratio}};
  for (const Landmark& L : impl_->setup.landmarks) r.emplace_back(L.name, L.ratio);
  return r;
}

Motion RobotRetarget::retarget(const Motion& mmm, RobotRetargetReport* report) const {
  const Setup& s = impl_->setup;
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name() || mmm.dof() != mmmLayout()->dof())
    throw InputError("retargeting to " + s.layout->name() + ": the input is not an MMM motion (layout " +
                     (mmm.layout ? mmm.layout->name() : std::string("none")) + ")");
  const int frames = mmm.frameCount(), n = s.layout->dof();
  const auto t0 = std::chrono::steady_clock::now();
  MmmPoser poser = impl_->mmm;
  std::vector<FrameTargets> targets(static_cast<size_t>(frames));
  std::vector<std::vector<Vector3d>> ankles(s.feet.size(), std::vector<Vector3d>(static_cast<size_t>(frames)));
  const double floor_z_m = impl_->mmmFloor(poser, mmm);
  for (int k = 0; k < frames; ++k) {
    poser.pose(mmm.frames.row(k));
    impl_->targets(poser, floor_z_m, targets[static_cast<size_t>(k)]);
    for (size_t f = 0; f < s.feet.size(); ++f) ankles[f][static_cast<size_t>(k)] = poser.p_world_m(s.feet[f].mmm_ankle);
  }
  std::vector<std::vector<char>> stance;
  for (size_t f = 0; f < s.feet.size(); ++f)
    stance.push_back(impl_->options.foot_contact && s.base_z >= 0
                         ? stancePhases(ankles[f], floor_z_m + s.feet[f].mmm_standing_ankle_m, mmm.timestamps_ms, impl_->options.stance)
                         : std::vector<char>(static_cast<size_t>(frames), 0));

  FrameProblem problem(s, impl_->options);
  Motion out(s.layout, frames);
  out.timestamps_ms = mmm.timestamps_ms;
  Eigen::VectorXd x = s.zero_row_qpos, x_previous;
  std::vector<std::optional<Vector3d>> pins(s.feet.size());
  RobotRetargetReport rep;
  rep.frames = frames;
  rep.stance_frames.assign(s.feet.size(), 0);
  for (const Foot& f : s.feet) rep.feet.push_back(f.name);
  for (int k = 0; k < frames; ++k) {
    const FrameTargets& t = targets[static_cast<size_t>(k)];
    int iterations = impl_->options.max_iterations;
    if (k == 0) {
      // Start at the target's place and heading; the rest from the zero pose.
      iterations *= kFirstFrameIterationFactor;
      if (s.base_x >= 0) x[s.base_x] = t.p_rw_pelvis.x();
      if (s.base_y >= 0) x[s.base_y] = t.p_rw_pelvis.y();
      if (s.base_z >= 0) x[s.base_z] = t.p_rw_pelvis.z();
      const int yaw = s.layout->componentIndex("base_yaw");
      if (yaw >= 0) {
        problem.pose(x);
        const Matrix3d R_now = Eigen::Map<const RowMat3>(problem.data().xmat + 9 * s.pelvis_body);
        const Matrix3d turn = t.R_rw_segment[static_cast<size_t>(s.pelvis_segment)] * R_now.transpose();
        x[yaw] += std::atan2(turn(1, 0), turn(0, 0));
      }
      // Without a floating base the start stays at the reference, maybe metres and radians from the
      // target, and the continuity term would pull the first frame back towards it (1e-4 of the way:
      // 0.03 mm per metre): solve once, then regularise towards that solution.
      if (s.base_z < 0) {
        const Eigen::VectorXd start = x;
        rep.iterations += problem.solve(t, pins, start, x, iterations).iterations;
      }
    }
    x_previous = x;
    // A foot that touches down is pinned where the unpinned solution puts it, sole on the floor.
    bool touchdown = false;
    for (size_t f = 0; f < s.feet.size(); ++f) {
      const bool now = stance[f][static_cast<size_t>(k)] != 0;
      if (!now) pins[f].reset();
      if (now && !pins[f]) touchdown = true;
    }
    if (touchdown) {
      const solve::LmResult r = problem.solve(t, pins, x_previous, x, iterations);
      rep.iterations += r.iterations;
      problem.pose(x);
      for (size_t f = 0; f < s.feet.size(); ++f)
        if (stance[f][static_cast<size_t>(k)] && !pins[f]) {
          Vector3d p = robotPoint(problem.data(), s.feet[f].robot);
          p.z() = s.floor_z_m + s.feet[f].site_height_m;
          pins[f] = p;
        }
    }
    const solve::LmResult r = problem.solve(t, pins, x_previous, x, iterations);
    rep.iterations += r.iterations;
    if (!r.converged) ++rep.frames_not_converged;
    for (size_t f = 0; f < s.feet.size(); ++f) rep.stance_frames[f] += pins[f] ? 1 : 0;
    for (int i = 0; i < n; ++i) out.frames(k, i) = x[i] / s.scale[static_cast<size_t>(i)];
  }
  rep.stance = std::move(stance);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = std::move(rep);
  return out;
}

std::vector<std::vector<double>> RobotRetarget::segmentErrorsDeg(const Motion& mmm, const Motion& robot) const {
  const Setup& s = impl_->setup;
  if (mmm.frameCount() != robot.frameCount()) throw std::invalid_argument("segmentErrorsDeg: different frame counts");
  MmmPoser poser = impl_->mmm;
  const double floor_z_m = impl_->mmmFloor(poser, mmm);
  sim::Data data(impl_->model);
  mjData* d = data.get();
  const mjModel* m = impl_->model.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  std::vector<std::vector<double>> err(s.segments.size());
  FrameTargets t;
  for (int k = 0; k < mmm.frameCount(); ++k) {
    poser.pose(mmm.frames.row(k));
    impl_->targets(poser, floor_z_m, t);
    for (size_t i = 0; i < s.qpos_adr.size(); ++i) d->qpos[s.qpos_adr[i]] = robot.frames(k, static_cast<Eigen::Index>(i)) * s.scale[i];
    mj_kinematics(m, d);
    for (size_t j = 0; j < s.segments.size(); ++j) {
      const Matrix3d R = Eigen::Map<const RowMat3>(d->xmat + 9 * s.segments[j].robot_body);
      err[j].push_back(rotationDistance(R, t.R_rw_segment[j]) * 180.0 / M_PI);
    }
  }
  return err;
}

}  // namespace mmmsim::converters

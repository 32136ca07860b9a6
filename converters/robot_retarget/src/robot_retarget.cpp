// Generic retargeting MMM → robot over a motion (see robot_retarget.hpp): targets from the MMM's
// forward kinematics, stance phases, then frame by frame the LM warm-started from the previous frame.
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"

#include <Eigen/Geometry>
#include <chrono>
#include <algorithm>
#include <cmath>
#include <limits>

#include "balance_track.hpp"
#include "com_path.hpp"
#include "foot_plan.hpp"
#include "frame_problem.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/rotation.hpp"
#include "settle_contacts.hpp"
#include "stance_phases.hpp"

namespace mmmsim::converters {

using namespace robot_retarget_detail;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

constexpr int kFirstFrameIterationFactor = 10;
constexpr double kJumpGuard_rad = 0.3;          // a hinge moving more than this in one frame …
constexpr double kHeldContinuityWeight = 1.0;   // … is solved again with this w_prev (per rad²)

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

/// The largest change of a hinge column (the base's six are skipped: translations are in m).
double largestHingeStep(const Eigen::VectorXd& a, const Eigen::VectorXd& b, int skip = 6) {
  return a.size() > skip ? (a - b).tail(a.size() - skip).cwiseAbs().maxCoeff() : 0.0;
}

/// One solve over the whole motion.
struct Pass {
  std::vector<Eigen::VectorXd> x;                                 ///< per frame, MuJoCo units
  std::vector<std::vector<std::optional<Vector3d>>> pins;         ///< per foot, per frame: its target
  std::vector<std::vector<Vector3d>> sites;                       ///< per foot, per frame: the solved site
  long long iterations = 0;
  int not_converged = 0;
};

/// The report's margins of a track (mm; over the frames with support).
void summarise(const BalanceTrack& t, const BalanceOptions& o, bool before, BalanceReport& b) {
  int support = 0, com_out = 0, zmp_out = 0;
  double com_min = std::numeric_limits<double>::infinity(), zmp_min = com_min;
  for (size_t k = 0; k < t.com_margin_m.size(); ++k) {
    if (std::isnan(t.com_margin_m[k])) continue;
    ++support;
    com_min = std::min(com_min, t.com_margin_m[k] * 1e3), zmp_min = std::min(zmp_min, t.zmp_margin_m[k] * 1e3);
    com_out += t.com_margin_m[k] * 1e3 < o.com_margin_mm;
    zmp_out += t.zmp_margin_m[k] * 1e3 < o.zmp_margin_mm;
  }
  if (!support) com_min = zmp_min = 0;
  b.support_frames = support;
  (before ? b.com_outside_before : b.com_outside_after) = com_out;
  (before ? b.zmp_outside_before : b.zmp_outside_after) = zmp_out;
  (before ? b.com_margin_min_before_mm : b.com_margin_min_after_mm) = com_min;
  (before ? b.zmp_margin_min_before_mm : b.zmp_margin_min_after_mm) = zmp_min;
  if (before) return;
  b.com_margin_mm.clear(), b.zmp_margin_mm.clear();
  for (size_t k = 0; k < t.com_margin_m.size(); ++k) b.com_margin_mm.push_back(t.com_margin_m[k] * 1e3), b.zmp_margin_mm.push_back(t.zmp_margin_m[k] * 1e3);
}

struct RobotRetarget::Impl {
  Impl(const sim::Model& robot, const LayoutPtr& layout, const models::RobotDefinition& def, double height_m, const RobotRetargetOptions& o)
      : model(robot), mmm(height_m), setup(buildSetup(model, layout, def, mmm, referenceRow(layout, def, o), o.limit_margin)), options(o) {}
  sim::Model model;  // shares the compiled model; setup points at this copy
  MmmPoser mmm;
  Setup setup;
  RobotRetargetOptions options;

  /// One pass. `stance` (the first pass): a foot that touches down is pinned where the unpinned
  /// solution of that frame puts it, sole on the floor. `plan` (later passes): its targets and
  /// lifts; `pelvis_shift`: per frame, added to the pelvis target; `warm`: per frame start values.
  Pass pass(FrameProblem& problem, const std::vector<FrameTargets>& targets, const std::vector<std::vector<char>>* stance,
            const FootPlan* plan, const std::vector<Vector3d>* pelvis_shift, const std::vector<Eigen::VectorXd>* warm,
            const std::vector<Eigen::Vector2d>* com_goal = nullptr) const {
    const Setup& s = setup;
    const int frames = static_cast<int>(targets.size());
    Pass out;
    out.pins.assign(s.feet.size(), std::vector<std::optional<Vector3d>>(static_cast<size_t>(frames)));
    out.sites.assign(s.feet.size(), std::vector<Vector3d>(static_cast<size_t>(frames)));
    std::vector<double> weight(s.feet.size(), options.contact_weight);
    std::vector<int> foot_segment;
    for (const Foot& f : s.feet) foot_segment.push_back(f.landmark >= 0 ? s.landmarks[static_cast<size_t>(f.landmark)].segment : -1);
    Eigen::VectorXd x = s.zero_row_qpos, x_previous;
    std::vector<std::optional<Vector3d>> pins(s.feet.size());
    std::vector<double> lift(s.feet.size(), 0.0);
    FrameTargets shifted;
    for (int k = 0; k < frames; ++k) {
      const size_t ks = static_cast<size_t>(k);
      const FrameTargets* t = &targets[ks];
      if (pelvis_shift) {
        shifted = targets[ks];
        shifted.p_rw_pelvis += (*pelvis_shift)[ks];
        // a foot's landmark is measured from the pelvis: its world target stays where it was
        for (size_t l = 0; l < s.landmarks.size(); ++l)
          if (s.landmarks[l].robot_root.body == s.pelvis_body) shifted.v_rw_landmark[l] -= (*pelvis_shift)[ks];
        if (com_goal) shifted.has_com = true, shifted.com_xy_m = (*com_goal)[ks];
        t = &shifted;
      }
      int iterations = options.max_iterations;
      if (warm && k == 0) {
        // Later passes start where the previous one started; then, as every pass, from the
        // previous frame (starting each frame at the previous pass's solution of that frame
        // mixed its basins in: the base jumped 50–70 mm back and forth at the hand-overs).
        x = (*warm)[0];
        x_previous = x;
      } else if (warm) {
        x_previous = x;
      } else {
        if (k == 0) {
          // Start at the target's place and heading; the rest from the zero pose.
          iterations *= kFirstFrameIterationFactor;
          if (s.base_x >= 0) x[s.base_x] = t->p_rw_pelvis.x();
          if (s.base_y >= 0) x[s.base_y] = t->p_rw_pelvis.y();
          if (s.base_z >= 0) x[s.base_z] = t->p_rw_pelvis.z();
          const int yaw = s.layout->componentIndex("base_yaw");
          if (yaw >= 0) {
            problem.pose(x);
            const Matrix3d R_now = Eigen::Map<const RowMat3>(problem.data().xmat + 9 * s.pelvis_body);
            const Matrix3d turn = t->R_rw_segment[static_cast<size_t>(s.pelvis_segment)] * R_now.transpose();
            x[yaw] += std::atan2(turn(1, 0), turn(0, 0));
          }
          // Without a floating base the start stays at the reference, maybe metres and radians from
          // the target, and the continuity term would pull the first frame back towards it (1e-4 of
          // the way: 0.03 mm per metre): solve once, then regularise towards that solution.
          if (s.base_z < 0) {
            const Eigen::VectorXd start = x;
            out.iterations += problem.solve(*t, pins, start, x, iterations).iterations;
          }
        }
        x_previous = x;
      }
      if (plan) {
        for (size_t f = 0; f < s.feet.size(); ++f) {
          pins[f] = plan->target[f][ks], lift[f] = plan->lift_m[f][ks];
          // the swing path's weight falls from w_c at the pins to the swing weight between the ramps
          const double envelope = plan->stance[f][ks] ? 0.0 : std::min(1.0, lift[f] / std::max(1e-9, options.swing.clearance_mm * 1e-3));
          weight[f] = std::pow(options.contact_weight, 1 - envelope) * std::pow(options.swing.weight, envelope);
        }
      } else {
        bool touchdown = false;
        for (size_t f = 0; f < s.feet.size(); ++f) {
          const bool now = (*stance)[f][ks] != 0;
          if (!now) pins[f].reset();
          if (now && !pins[f]) touchdown = true;
        }
        if (touchdown) {
          const solve::LmResult r = problem.solve(*t, pins, x_previous, x, iterations);
          out.iterations += r.iterations;
          problem.pose(x);
          for (size_t f = 0; f < s.feet.size(); ++f)
            if ((*stance)[f][ks] && !pins[f]) {
              Vector3d p = robotPoint(problem.data(), s.feet[f].robot);
              p.z() = s.floor_z_m + s.feet[f].site_height_m;
              pins[f] = p;
            }
        }
      }
      // A pinned foot stands flat: its target keeps only the human foot's heading (the human's
      // tilt and heel-off would fight the pin and the floor residuals); a planned swing foot turns
      // to the human's orientation within the ramps (no step in the ankle at lift-off).
      std::vector<double> human_share(s.feet.size(), 1.0);
      bool flat = false;
      for (size_t f = 0; f < s.feet.size(); ++f) {
        if (foot_segment[f] < 0 || !pins[f]) continue;
        human_share[f] = plan && !plan->stance[f][ks] ? std::min(1.0, lift[f] / std::max(1e-9, options.swing.clearance_mm * 1e-3)) : 0.0;
        flat |= human_share[f] < 1.0;
      }
      if (flat) {
        if (t != &shifted) shifted = *t, t = &shifted;
        for (size_t f = 0; f < s.feet.size(); ++f) {
          if (foot_segment[f] < 0 || !pins[f] || human_share[f] >= 1.0) continue;
          Matrix3d& R = shifted.R_rw_segment[static_cast<size_t>(foot_segment[f])];
          const Eigen::Quaterniond q_flat(flatOnFloor(s, foot_segment[f], R));
          R = q_flat.slerp(human_share[f], Eigen::Quaterniond(R)).toRotationMatrix();
        }
      }
      const Eigen::VectorXd x_start = x;
      solve::LmResult r = problem.solve(*t, pins, x_previous, x, iterations, lift, weight);
      out.iterations += r.iterations;
      // A planned pass must not jump to another configuration between two frames (JUMP: 0.5 rad):
      // such a frame is solved again from its start, held towards the previous frame.
      if (plan && k > 0 && largestHingeStep(x, x_previous) > kJumpGuard_rad) {
        Eigen::VectorXd x_held = x_start;
        problem.setContinuityWeight(kHeldContinuityWeight);
        const solve::LmResult held = problem.solve(*t, pins, x_previous, x_held, iterations, lift, weight);
        problem.setContinuityWeight(options.previous_weight);
        out.iterations += held.iterations;
        if (largestHingeStep(x_held, x_previous) < largestHingeStep(x, x_previous)) x = x_held, r = held;
      }
      if (!r.converged) ++out.not_converged;
      problem.pose(x);
      for (size_t f = 0; f < s.feet.size(); ++f) out.pins[f][ks] = pins[f], out.sites[f][ks] = robotPoint(problem.data(), s.feet[f].robot);
      out.x.push_back(x);
    }
    return out;
  }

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
  const RobotRetargetOptions& o = impl_->options;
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
  const bool legged = o.foot_contact && s.base_z >= 0 && !s.feet.empty();
  std::vector<std::vector<char>> stance;
  for (size_t f = 0; f < s.feet.size(); ++f)
    stance.push_back(legged ? stancePhases(ankles[f], floor_z_m + s.feet[f].mmm_standing_ankle_m, mmm.timestamps_ms, o.stance)
                            : std::vector<char>(static_cast<size_t>(frames), 0));
  std::vector<double> t_s;
  for (double t : mmm.timestamps_ms) t_s.push_back(t * 1e-3);

  FrameProblem problem(s, o);
  RobotRetargetReport rep;
  rep.frames = frames;
  for (const Foot& f : s.feet) rep.feet.push_back(f.name);
  auto account = [&](const Pass& p) {
    rep.iterations += p.iterations;
    rep.frames_not_converged = p.not_converged;  // of the last pass: the output's
    ++rep.passes;
  };
  std::vector<std::vector<char>> pinned = stance;
  const bool planned = legged && o.swing.enabled;
  Pass result;
  if (planned) {
    // Pass 1 only finds where the stance feet stand and where the free feet go: without the
    // self-distance term (no foot is near another body) and stopping at the LM's default
    // tolerances. The planned passes below solve from frame 0 again. 1.3× faster in all.
    RobotRetargetOptions o_first = o;
    o_first.self_collision = false;
    FrameProblem first(s, o_first, solve::LmSettings{});
    result = impl_->pass(first, targets, &stance, nullptr, nullptr, nullptr);
  } else {
    result = impl_->pass(problem, targets, &stance, nullptr, nullptr, nullptr);
  }
  account(result);
  if (planned) {
    FootPlanInput in;
    in.t_s = t_s;
    in.pins = result.pins;
    in.mmm_ankle_m = ankles;
    in.site_m = result.sites;
    for (const Foot& f : s.feet) in.mmm_standing_ankle_z_m.push_back(floor_z_m + f.mmm_standing_ankle_m);
    in.leg_ratio = s.leg_ratio;
    FootPlanSettings fs;
    fs.clearance_m = o.swing.clearance_mm * 1e-3;
    fs.ramp_s = o.swing.ramp_ms * 1e-3;
    fs.flight_to_support = o.swing.flight_to_support;
    fs.min_double_support_s = o.balance.enabled ? o.balance.min_double_support_ms * 1e-3 : 0.0;
    const FootPlan plan = planFeet(in, fs);
    rep.flights = plan.flights;
    rep.flight_frames = plan.flight_frames;
    rep.largest_flight_shift_mm = plan.largest_flight_shift_m * 1e3;
    rep.merged_swings = plan.merged_swings;
    rep.lengthened_double_supports = plan.lengthened_double_supports;
    pinned = plan.stance;
    result = impl_->pass(problem, targets, nullptr, &plan, &plan.shift_m, &result.x);
    account(result);
    BalanceTrack track = trackBalance(s, result.x, plan.stance, t_s);
    BalanceReport& b = rep.balance;
    summarise(track, o.balance, /*before=*/true, b);
    if (o.balance.enabled) {
      b.applied = true;
      ComPathInput ci{t_s, track.com_xy_m, track.com_height_m, track.support};
      ComPathSettings cs;
      cs.static_margin_m = (o.balance.com_margin_mm + o.balance.plan_slack_mm) * 1e-3;
      cs.zmp_margin_m = (o.balance.zmp_margin_mm + o.balance.plan_slack_mm) * 1e-3;
      const std::vector<Eigen::Vector2d> delta = planComShift(ci, cs);
      std::vector<Eigen::Vector2d> goal(static_cast<size_t>(frames));
      std::vector<Vector3d> shift = plan.shift_m;
      for (size_t k = 0; k < goal.size(); ++k) {
        goal[k] = track.com_xy_m[k] + delta[k];
        shift[k].head<2>() += delta[k];
      }
      for (int it = 0; it < o.balance.max_iterations; ++it) {
        result = impl_->pass(problem, targets, nullptr, &plan, &shift, &result.x, &goal);
        account(result);
        ++b.iterations;
        track = trackBalance(s, result.x, plan.stance, t_s);
        double worst_m = 0;
        for (size_t k = 0; k < goal.size(); ++k) worst_m = std::max(worst_m, (goal[k] - track.com_xy_m[k]).norm());
        if (worst_m < o.balance.tolerance_mm * 1e-3) break;
        for (size_t k = 0; k < goal.size(); ++k) shift[k].head<2>() += goal[k] - track.com_xy_m[k];
      }
      for (size_t k = 0; k < goal.size(); ++k)
        b.largest_pelvis_shift_mm = std::max(b.largest_pelvis_shift_mm, 1e3 * (shift[k] - plan.shift_m[k]).head<2>().norm());
    }
    summarise(track, o.balance, /*before=*/false, b);
  }
  Motion out(s.layout, frames);
  out.timestamps_ms = mmm.timestamps_ms;
  for (int k = 0; k < frames; ++k)
    for (int i = 0; i < n; ++i) out.frames(k, i) = result.x[static_cast<size_t>(k)][i] / s.scale[static_cast<size_t>(i)];
  rep.stance_frames.assign(s.feet.size(), 0);
  for (size_t f = 0; f < s.feet.size(); ++f) rep.stance_frames[f] = static_cast<int>(std::count(pinned[f].begin(), pinned[f].end(), 1));
  rep.stance = std::move(pinned);
  rep.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (report) *report = std::move(rep);
  return out;
}

Motion RobotRetarget::settleContacts(const Motion& path, const Motion& planned, const std::vector<std::vector<char>>& stance,
                                    SettleReport* report) const {
  const Setup& s = impl_->setup;
  const int frames = path.frameCount(), n = s.layout->dof();
  const auto columns = [&](const Motion& m, const char* what) {
    if (!m.layout || m.layout->name() != s.layout->name() || m.dof() != n || m.frameCount() != frames)
      throw InputError(std::string("settling onto the contacts of ") + s.layout->name() + ": the " + what + " is not a " + s.layout->name() +
                       " motion of " + std::to_string(frames) + " frames");
    std::vector<Eigen::VectorXd> x(static_cast<size_t>(frames), Eigen::VectorXd(n));
    for (int k = 0; k < frames; ++k)
      for (int i = 0; i < n; ++i) x[static_cast<size_t>(k)][i] = m.frames(k, i) * s.scale[static_cast<size_t>(i)];
    return x;
  };
  std::vector<Eigen::VectorXd> x = columns(path, "path");
  const std::vector<Eigen::VectorXd> plan = columns(planned, "plan");
  std::vector<double> t_s;
  for (double t : path.timestamps_ms) t_s.push_back(t * 1e-3);
  // sideways held below the height the foot plan starts moving at (foot_plan.cpp), free at the clearance
  const double clearance_m = impl_->options.swing.clearance_mm * 1e-3;
  const SettleReport r = settleOnContacts(s, impl_->options, plan, stance, t_s, impl_->options.swing.ramp_ms * 1e-3, kSwingMoveShare * clearance_m,
                                          clearance_m, x);
  Motion out(s.layout, frames);
  out.timestamps_ms = path.timestamps_ms;
  for (int k = 0; k < frames; ++k)
    for (int i = 0; i < n; ++i) out.frames(k, i) = x[static_cast<size_t>(k)][i] / s.scale[static_cast<size_t>(i)];
  if (report) *report = r;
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

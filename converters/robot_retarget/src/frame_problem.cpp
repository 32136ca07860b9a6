// One frame's residuals and normal equations (see frame_problem.hpp and robot_retarget.hpp).
#include "frame_problem.hpp"

#include <Eigen/Geometry>
#include <cmath>

#include "mmmsim/sim/contact_tuning.hpp"

namespace mmmsim::converters::robot_retarget_detail {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

/// log(R · R_targetᵀ) as a rotation vector (world frame).
Vector3d rotationError(const Matrix3d& R, const Matrix3d& R_target) {
  const Eigen::AngleAxisd aa(R * R_target.transpose());
  return aa.angle() * aa.axis();
}

// Pairs are reported up to this far beyond the clearance (room to see a pair approach before its
// residual switches on); the shifted-penalty rounds and when a distance counts as reached.
constexpr double kContactHorizon_m = 0.04;
constexpr int kPenaltyRounds = 6;
constexpr double kDistanceTolerance_m = 1e-5;

solve::LmSettings frameSettings() {
  solve::LmSettings s;
  // rad / m and fraction of the cost: far below what the checks or the scores resolve. Looser
  // (1e-5 / 1e-4) is 1.7× faster but moves clap's hands to another compromise (p95 8° → 14°): the
  // per-frame solves follow each other, so where they stop decides the next frame's basin.
  s.step_tolerance = 1e-6;
  s.cost_tolerance = 1e-6;
  return s;
}

}  // namespace

FrameProblem::FrameProblem(const Setup& setup, const RobotRetargetOptions& options) : FrameProblem(setup, options, frameSettings()) {}

FrameProblem::FrameProblem(const Setup& setup, const RobotRetargetOptions& options, const solve::LmSettings& settings)
    : setup_(setup),
      options_(options),
      copy_(*setup.model, [c = options.self_clearance_m](mjModel& m) { sim::tuneForContactQueries(m, c + kContactHorizon_m); }),
      lm_(setup.lower, setup.upper, settings),
      previous_weight_(options.previous_weight),
      distance_gradient_(*copy_.model()) {
  const mjModel* m = copy_.model();
  mjData* d = copy_.data();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  r_segment_.resize(setup.segments.size());
  r_landmark_.resize(setup.landmarks.size());
  r_pin_.resize(setup.feet.size());
  r_sole_.resize(setup.soles.size());
  for (const SoleSphere& sole : setup.soles) {
    int foot = -1;
    for (size_t f = 0; f < setup.feet.size(); ++f)
      if (setup.feet[f].robot.body == sole.body) foot = static_cast<int>(f);
    sole_foot_.push_back(foot);
  }
  lift_m_.assign(setup.feet.size(), 0.0);
  root_body_ = setup.pelvis_body >= 0 ? m->body_rootid[setup.pelvis_body] : 0;
  total_mass_ = 0;
  for (int b = 0; b < m->nbody; ++b)
    if (m->body_rootid[b] == root_body_) total_mass_ += m->body_mass[b];
  if (!(total_mass_ > 0)) total_mass_ = 1;
  // The balance moves the CoM by translating the base only (its share of the CoM's Jacobian): the
  // joints keep following the human — with the legs' and the base yaw's columns the solver twisted
  // the hips and the pelvis (JUMP) and swung the arms into the hips to move the CoM.
  for (size_t i = 0; i < setup.dof_adr.size(); ++i)
    carries_.push_back(static_cast<int>(i) == setup.base_x || static_cast<int>(i) == setup.base_y);
  jacp_.resize(3, m->nv), jacr_.resize(3, m->nv), jacp_root_.resize(3, m->nv);
  J_.resize(3, static_cast<Eigen::Index>(setup.qpos_adr.size()));
}

void FrameProblem::pose(const Eigen::VectorXd& x) { copy_.setQposAt(setup_.qpos_adr, x.data()); }

double FrameProblem::minSelfDistance(const Eigen::VectorXd& x) {
  pose(x);
  mj_collision(copy_.model(), copy_.data());
  return sim::smallestSelfDistance(*copy_.model(), *copy_.data());
}

solve::LmResult FrameProblem::solve(const FrameTargets& targets, const std::vector<std::optional<Vector3d>>& pins,
                                    const Eigen::VectorXd& x_previous, Eigen::VectorXd& x, int max_iterations,
                                    const std::vector<double>& lift_m, const std::vector<double>& pin_weight) {
  targets_ = &targets;
  pin_sqrt_w_.resize(lift_m_.size());
  for (size_t f = 0; f < lift_m_.size(); ++f) {
    lift_m_[f] = f < lift_m.size() ? lift_m[f] : 0.0;
    pin_sqrt_w_[f] = std::sqrt(f < pin_weight.size() ? pin_weight[f] : options_.contact_weight);
  }
  pins_ = &pins;
  x_previous_ = x_previous;
  if (!options_.self_collision) {
    target_distance_m_ = -INFINITY;  // no pair pays
    return lm_.solve(*this, x, max_iterations);
  }
  // The penalty's optimum lies a little inside its target (where the other terms' pull balances
  // it); moving the target out by the deficit and solving again (the shifted-penalty form of the
  // augmented Lagrangian method, as adapt's constrained retargeting) reaches the constraint.
  const double wanted_m = options_.self_clearance_m + options_.self_buffer_m;
  double shift_m = carried_shift_m_;
  solve::LmResult total;
  if (!solved_once_) {
    // The very first solve starts from the reference pose, not from a collision-free neighbour:
    // where that start has pairs inside each other (ARMAR-III's hanging arm clamped into its
    // shoulder range), the penalty's gradient points anywhere and the whole motion follows the
    // branch it picks. Solve without the term first; the rounds then start near the optimum.
    solved_once_ = true;
    target_distance_m_ = -INFINITY;
    total = lm_.solve(*this, x, max_iterations);
  }
  for (int round = 0; round < kPenaltyRounds; ++round) {
    target_distance_m_ = wanted_m + shift_m;
    const solve::LmResult r = lm_.solve(*this, x, max_iterations);
    total.iterations += r.iterations;
    total.converged = r.converged;
    total.cost = r.cost;
    const double d_min = minSelfDistance(x);
    if (d_min >= target_distance_m_) shift_m = 0;  // no pair was held back: the next frame starts unshifted
    if (d_min >= wanted_m - kDistanceTolerance_m) break;
    shift_m += wanted_m - d_min + kDistanceTolerance_m;
  }
  carried_shift_m_ = shift_m;
  return total;
}

double FrameProblem::cost(const Eigen::VectorXd& x) {
  pose(x);
  const mjData& d = *copy_.data();
  const double so = std::sqrt(options_.orientation_weight), sl = std::sqrt(options_.landmark_weight);
  double c = 0;
  for (size_t k = 0; k < setup_.segments.size(); ++k) {
    const Matrix3d R = Eigen::Map<const RowMat3>(d.xmat + 9 * setup_.segments[k].robot_body);
    r_segment_[k] = so * std::sqrt(setup_.segments[k].weight) * rotationError(R, targets_->R_rw_segment[k]);
    c += r_segment_[k].squaredNorm();
  }
  for (size_t k = 0; k < setup_.landmarks.size(); ++k) {
    const Landmark& L = setup_.landmarks[k];
    r_landmark_[k] = sl / L.length_m * (robotPoint(d, L.robot) - robotPoint(d, L.robot_root) - targets_->v_rw_landmark[k]);
    c += r_landmark_[k].squaredNorm();
  }
  r_pelvis_ = std::sqrt(options_.pelvis_weight) / setup_.leg_length_m *
              (Vector3d(Eigen::Map<const Vector3d>(d.xpos + 3 * setup_.pelvis_body)) - targets_->p_rw_pelvis).cwiseProduct(setup_.pelvis_axes);
  c += r_pelvis_.squaredNorm();
  if (targets_->has_com) {
    // The robot's CoM from the body CoMs mj_kinematics placed (subtree_com needs mj_comPos).
    const mjModel* m = setup_.model->get();
    Vector3d com = Vector3d::Zero();
    for (int b = 0; b < m->nbody; ++b)
      if (m->body_rootid[b] == root_body_) com += m->body_mass[b] * Eigen::Map<const Vector3d>(d.xipos + 3 * b);
    com /= total_mass_;
    r_com_.head<2>() = std::sqrt(options_.balance.com_weight) * (com.head<2>() - targets_->com_xy_m);
    r_com_.z() = 0;
    c += r_com_.squaredNorm();
  }
  for (size_t f = 0; f < setup_.feet.size(); ++f) {
    if (!(*pins_)[f]) continue;
    r_pin_[f] = pin_sqrt_w_[f] * (robotPoint(d, setup_.feet[f].robot) - *(*pins_)[f]);
    c += r_pin_[f].squaredNorm();
  }
  // One-sided: only a sphere below the floor (plus a swing foot's clearance) has a residual.
  for (size_t k = 0; k < setup_.soles.size(); ++k) {
    const double lift_m = sole_foot_[k] >= 0 ? lift_m_[static_cast<size_t>(sole_foot_[k])] : 0.0;
    const double gap_m = soleCentre(d, setup_.soles[k]).z() - setup_.soles[k].radius_m - setup_.floor_z_m - lift_m;
    r_sole_[k] = gap_m < 0 ? std::sqrt(options_.floor_weight) * gap_m : 0.0;
    c += r_sole_[k] * r_sole_[k];
  }
  c += continuity_per_column_.size() ? (continuity_per_column_.array() * (x - x_previous_).array().square()).sum()
                                     : previous_weight_ * (x - x_previous_).squaredNorm();
  active_.clear();
  if (options_.self_collision) {
    mj_collision(copy_.model(), copy_.data());
    sim::selfContactsCloserThan(*copy_.model(), d, target_distance_m_, active_);
    for (int k : active_) {
      const double violation_m = target_distance_m_ - d.contact[k].dist;
      c += options_.collision_weight * violation_m * violation_m;
    }
  }
  return 0.5 * c;
}

void FrameProblem::columns(const Jac& jac, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) const {
  for (size_t i = 0; i < setup_.dof_adr.size(); ++i) J.col(static_cast<Eigen::Index>(i)) = jac.col(setup_.dof_adr[i]);
}

void FrameProblem::accumulate(const Eigen::Matrix<double, 3, Eigen::Dynamic>& J, const Vector3d& r, Eigen::MatrixXd& H,
                              Eigen::VectorXd& g) const {
  H.noalias() += J.transpose() * J;
  g.noalias() += J.transpose() * r;
}

void FrameProblem::normalEquations(const Eigen::VectorXd& x, Eigen::MatrixXd& H, Eigen::VectorXd& g) {
  const mjModel* m = copy_.model();
  mjData* d = copy_.data();
  mj_comPos(m, d);  // mj_jac needs cdof and the subtree centres of this configuration
  H.setZero();
  g.setZero();
  const double so = std::sqrt(options_.orientation_weight), sl = std::sqrt(options_.landmark_weight);
  // The rotation residual's Jacobian is the angular-velocity Jacobian (exact at zero error; the
  // usual Gauss–Newton approximation elsewhere, as in adapt's constrained retargeting).
  for (size_t k = 0; k < setup_.segments.size(); ++k) {
    mj_jacBody(m, d, nullptr, jacr_.data(), setup_.segments[k].robot_body);
    columns(jacr_, J_);
    J_ *= so * std::sqrt(setup_.segments[k].weight);
    accumulate(J_, r_segment_[k], H, g);
  }
  auto pointJac = [&](const RobotPoint& p, Jac& out) {
    if (p.site >= 0)
      mj_jacSite(m, d, out.data(), nullptr, p.site);
    else
      mj_jacBody(m, d, out.data(), nullptr, p.body);
  };
  for (size_t k = 0; k < setup_.landmarks.size(); ++k) {
    const Landmark& L = setup_.landmarks[k];
    pointJac(L.robot, jacp_);
    pointJac(L.robot_root, jacp_root_);
    jacp_ -= jacp_root_;
    columns(jacp_, J_);
    J_ *= sl / L.length_m;
    accumulate(J_, r_landmark_[k], H, g);
  }
  if (setup_.pelvis_axes.any()) {
    mj_jacBody(m, d, jacp_.data(), nullptr, setup_.pelvis_body);
    columns(jacp_, J_);
    J_ = (std::sqrt(options_.pelvis_weight) / setup_.leg_length_m * setup_.pelvis_axes).asDiagonal() * J_;
    accumulate(J_, r_pelvis_, H, g);
  }
  if (targets_->has_com) {
    mj_jacSubtreeCom(m, d, jacp_.data(), root_body_);
    columns(jacp_, J_);
    for (Eigen::Index i = 0; i < J_.cols(); ++i)
      if (!carries_[static_cast<size_t>(i)]) J_.col(i).setZero();
    J_ *= std::sqrt(options_.balance.com_weight);
    J_.row(2).setZero();
    accumulate(J_, r_com_, H, g);
  }
  for (size_t f = 0; f < setup_.feet.size(); ++f) {
    if (!(*pins_)[f]) continue;
    pointJac(setup_.feet[f].robot, jacp_);
    columns(jacp_, J_);
    J_ *= pin_sqrt_w_[f];
    accumulate(J_, r_pin_[f], H, g);
  }
  for (size_t k = 0; k < setup_.soles.size(); ++k) {
    if (r_sole_[k] == 0.0) continue;
    const Vector3d centre = soleCentre(*d, setup_.soles[k]);
    mj_jac(m, d, jacp_.data(), nullptr, centre.data(), setup_.soles[k].body);
    Eigen::RowVectorXd row(J_.cols());
    for (size_t i = 0; i < setup_.dof_adr.size(); ++i) row[static_cast<Eigen::Index>(i)] = jacp_(2, setup_.dof_adr[i]);
    row *= std::sqrt(options_.floor_weight);
    H.noalias() += row.transpose() * row;
    g.noalias() += row.transpose() * r_sole_[k];
  }
  // Self-distance: residual √w·(target − dist), d(residual)/dq = −√w·∂dist/∂q.
  for (int k : active_) {
    const mjContact& con = d->contact[k];
    distance_gradient_.compute(*m, *d, con, setup_.dof_adr, Jd_);
    H.noalias() += options_.collision_weight * Jd_ * Jd_.transpose();
    g.noalias() -= options_.collision_weight * (target_distance_m_ - con.dist) * Jd_;
  }
  if (continuity_per_column_.size()) {
    H.diagonal() += continuity_per_column_;
    g.array() += continuity_per_column_.array() * (x - x_previous_).array();
  } else {
    H.diagonal().array() += previous_weight_;
    g.noalias() += previous_weight_ * (x - x_previous_);
  }
}

}  // namespace mmmsim::converters::robot_retarget_detail

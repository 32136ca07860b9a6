// Constrained retargeting of one frame (see constrained_retarget.hpp).
#include "mmmsim/converters/adapt/constrained_retarget.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <stdexcept>

#include "mmmsim/converters/solve/bounded_lm.hpp"
#include "mmmsim/sim/contact_tuning.hpp"
#include "mmmsim/sim/self_distance.hpp"

namespace mmmsim::adapt {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;
using Lm = solve::BoundedLm<Eigen::Dynamic>;

// Pairs are reported by the copy up to this far beyond the clearance: the largest buffer a
// re-check round may ask for plus room to see a pair approach before its residual switches on.
constexpr double kContactHorizon_m = 0.04;
// Outer rounds of the shifted penalty, and how close to clearance + buffer counts as reached.
constexpr int kPenaltyRounds = 6;
constexpr double kDistanceTolerance_m = 1e-5;
constexpr int kFirstFrameIterationFactor = 10;
constexpr double kStepAllowance = 0.03;  // [rad or m] beyond the target's own change, per frame

Vector3d rotationError(const Matrix3d& R, const Matrix3d& R_target) {
  const Eigen::AngleAxisd aa(R * R_target.transpose());
  return aa.angle() * aa.axis();
}

}  // namespace

class ConstrainedRetarget::Problem final : public solve::LeastSquaresProblem<Eigen::Dynamic> {
 public:
  Problem(const RetargetSetup& setup, const RetargetOptions& options)
      : setup_(setup),
        options_(options),
        copy_(*setup.model, [c = options.clearance_m](mjModel& m) { sim::tuneForContactQueries(m, c + kContactHorizon_m); }),
        lm_(setup.lower, setup.upper, solveSettings()) {
    const mjModel* m = copy_.model();
    const int n = static_cast<int>(setup.qpos_adr.size());
    if (n == 0 || setup.lower.size() != n || setup.upper.size() != n) throw std::invalid_argument("ConstrainedRetarget: bounds and variables differ in size");
    for (int adr : setup.qpos_adr) {
      int joint = -1;
      for (int j = 0; j < m->njnt; ++j)
        if (m->jnt_qposadr[j] == adr) joint = j;
      if (joint < 0 || (m->jnt_type[joint] != mjJNT_HINGE && m->jnt_type[joint] != mjJNT_SLIDE))
        throw std::invalid_argument("ConstrainedRetarget: a variable is not a hinge or slide of the model");
      dof_adr_.push_back(m->jnt_dofadr[joint]);
    }
    for (const SegmentTarget& s : setup.segments)
      if (s.body <= 0 || s.body >= m->nbody) throw std::invalid_argument("ConstrainedRetarget: bad segment body " + s.name);
    for (const HandTarget& h : setup.hands)
      if (h.body <= 0 || h.body >= m->nbody || !(h.arm_length_m > 0)) throw std::invalid_argument("ConstrainedRetarget: bad hand " + h.name);
    R_target_.resize(setup.segments.size());
    p_target_.resize(setup.hands.size());
    jacp_.resize(3, m->nv);
    jacr_.resize(3, m->nv);
    J_.resize(3, n);
    Jd_.resize(n);
    active_.reserve(static_cast<size_t>(m->nconmax));
  }

  int variables() const { return static_cast<int>(dof_adr_.size()); }
  const RetargetOptions& options() const { return options_; }

  FrameOutcome solve(const Eigen::VectorXd& q_ref, const Eigen::VectorXd* q_previous, double buffer_m, Eigen::VectorXd& q,
                     int max_iterations) {
    FrameOutcome out;
    out.solved = true;
    // Targets: the segment frames and hand centres of the closed-form solution.
    pose(q_ref);
    const mjData* d = copy_.data();
    for (size_t s = 0; s < setup_.segments.size(); ++s) R_target_[s] = Eigen::Map<const RowMat3>(d->xmat + 9 * setup_.segments[s].body);
    for (size_t h = 0; h < setup_.hands.size(); ++h) p_target_[h] = Eigen::Map<const Vector3d>(d->xpos + 3 * setup_.hands[h].body);
    q_ref_ = q_ref;
    has_previous_ = q_previous != nullptr;
    if (has_previous_) q_previous_ = *q_previous;
    // The penalty's optimum lies a little inside its target (where the segments' pull balances
    // it); moving the target out by the deficit and solving again (the shifted-penalty form of the
    // augmented Lagrangian method) converges to the constraint itself in a few rounds.
    const double wanted_m = options_.clearance_m + buffer_m;
    // Start from the shift the previous frame ended with: consecutive frames need about the same,
    // and starting from 0 would let each frame sink in and climb out again.
    double shift_m = q_previous ? carried_shift_m_ : 0.0;
    // Within a run, each joint may move at most as much as its target moved plus kStepAllowance
    // from the previous frame: the solution follows its branch instead of jumping to another local
    // optimum (the arm to the other side of an obstacle). Without a feasible solution there, the
    // whole range is tried.
    const bool boxed = q_previous && last_ref_.size() == q_ref.size();
    if (boxed) {
      const Eigen::VectorXd reach = (q_ref - last_ref_).cwiseAbs().array() + kStepAllowance;
      lm_.setBounds((*q_previous - reach).cwiseMax(setup_.lower), (*q_previous + reach).cwiseMin(setup_.upper));
      q = q.cwiseMax(lm_.lower()).cwiseMin(lm_.upper());
    }
    last_ref_ = q_ref;
    const Eigen::VectorXd start = q;
    for (int attempt = 0; attempt < (boxed ? 2 : 1); ++attempt) {
      if (attempt == 1) {
        if (out.min_distance_m >= wanted_m - kDistanceTolerance_m) break;
        lm_.setBounds(setup_.lower, setup_.upper);
        q = start;
        shift_m = carried_shift_m_;
      }
      solveWithPenaltyRounds(wanted_m, shift_m, q, max_iterations, out);
    }
    if (boxed) lm_.setBounds(setup_.lower, setup_.upper);
    carried_shift_m_ = shift_m;
    out.feasible = inBounds(q) && out.min_distance_m >= wanted_m - kDistanceTolerance_m;
    return out;
  }

  /// The shifted-penalty rounds of one frame at the solver's current bounds.
  void solveWithPenaltyRounds(double wanted_m, double& shift_m, Eigen::VectorXd& q, int max_iterations, FrameOutcome& out) {
    for (int round = 0; round < kPenaltyRounds; ++round) {
      target_distance_m_ = wanted_m + shift_m;
      const solve::LmResult r = lm_.solve(*this, q, max_iterations);
      out.iterations += r.iterations;
      out.converged = r.converged;
      out.min_distance_m = minDistance(q);
      if (out.min_distance_m >= wanted_m - kDistanceTolerance_m) break;
      shift_m += wanted_m - out.min_distance_m + kDistanceTolerance_m;
    }
  }

  double minDistance(const Eigen::VectorXd& q) {
    pose(q);
    mj_collision(copy_.model(), copy_.data());
    return sim::smallestSelfDistance(*copy_.model(), *copy_.data());
  }

  bool inBounds(const Eigen::VectorXd& q) const {
    for (int i = 0; i < q.size(); ++i)
      if (!(q[i] >= setup_.lower[i] && q[i] <= setup_.upper[i])) return false;
    return true;
  }

  double cost(const Eigen::VectorXd& x) override {
    pose(x);
    const mjModel* m = copy_.model();
    mjData* d = copy_.data();
    mj_collision(m, d);
    double cost = 0;
    for (size_t s = 0; s < setup_.segments.size(); ++s) {
      const Matrix3d R = Eigen::Map<const RowMat3>(d->xmat + 9 * setup_.segments[s].body);
      cost += setup_.segments[s].weight * rotationError(R, R_target_[s]).squaredNorm();
    }
    for (size_t h = 0; h < setup_.hands.size(); ++h) {
      const HandTarget& hand = setup_.hands[h];
      const Vector3d p = Eigen::Map<const Vector3d>(d->xpos + 3 * hand.body);
      cost += hand.weight * ((p - p_target_[h]) / hand.arm_length_m).squaredNorm();
    }
    cost += options_.prior_weight * (x - q_ref_).squaredNorm();
    if (has_previous_) cost += options_.previous_weight * (x - q_previous_).squaredNorm();
    sim::selfContactsCloserThan(*m, *d, target_distance_m_, active_);
    for (int c : active_) {
      const double violation = target_distance_m_ - d->contact[c].dist;
      cost += options_.collision_weight * violation * violation;
    }
    return 0.5 * cost;
  }

  void normalEquations(const Eigen::VectorXd& x, Eigen::MatrixXd& H, Eigen::VectorXd& g) override {
    const mjModel* m = copy_.model();
    mjData* d = copy_.data();
    mj_comPos(m, d);  // mj_jac needs cdof and the subtree centres
    const int n = variables();
    H.setZero(n, n);
    g.setZero(n);
    for (size_t s = 0; s < setup_.segments.size(); ++s) {
      const SegmentTarget& seg = setup_.segments[s];
      const Matrix3d R = Eigen::Map<const RowMat3>(d->xmat + 9 * seg.body);
      const Vector3d e = rotationError(R, R_target_[s]);
      mj_jacBody(m, d, nullptr, jacr_.data(), seg.body);
      gather(jacr_);
      accumulate(J_, e, seg.weight, H, g);
    }
    for (size_t h = 0; h < setup_.hands.size(); ++h) {
      const HandTarget& hand = setup_.hands[h];
      const Vector3d p = Eigen::Map<const Vector3d>(d->xpos + 3 * hand.body);
      mj_jacBody(m, d, jacp_.data(), nullptr, hand.body);
      gather(jacp_);
      const double w = hand.weight / (hand.arm_length_m * hand.arm_length_m);
      accumulate(J_, p - p_target_[h], w, H, g);
    }
    H.diagonal().array() += options_.prior_weight;
    g += options_.prior_weight * (x - q_ref_);
    if (has_previous_) {
      H.diagonal().array() += options_.previous_weight;
      g += options_.previous_weight * (x - q_previous_);
    }
    for (int c : active_) {
      const mjContact& con = d->contact[c];
      distance_gradient_.compute(*m, *d, con, dof_adr_, Jd_);
      const double violation = target_distance_m_ - con.dist;  // residual √w·violation, d(residual)/dq = −√w·Jd
      H.noalias() += options_.collision_weight * Jd_ * Jd_.transpose();
      g.noalias() -= options_.collision_weight * violation * Jd_;
    }
  }

 private:
  static solve::LmSettings solveSettings() {
    solve::LmSettings s;
    s.step_tolerance = 1e-7;
    s.cost_tolerance = 1e-7;
    return s;
  }

  void pose(const Eigen::VectorXd& q) {
    copy_.setQposAt(setup_.qpos_adr, q.data());
  }

  // J_ = the variables' columns of a 3 × nv Jacobian.
  void gather(const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>& jac) {
    for (int i = 0; i < J_.cols(); ++i) J_.col(i) = jac.col(dof_adr_[static_cast<size_t>(i)]);
  }

  static void accumulate(const Eigen::Matrix<double, 3, Eigen::Dynamic>& J, const Vector3d& e, double w, Eigen::MatrixXd& H, Eigen::VectorXd& g) {
    H.noalias() += w * J.transpose() * J;
    g.noalias() += w * J.transpose() * e;
  }

  const RetargetSetup setup_;
  const RetargetOptions options_;
  sim::ModelCopy copy_;
  Lm lm_;
  std::vector<int> dof_adr_;
  std::vector<Matrix3d> R_target_;
  std::vector<Vector3d> p_target_;
  Eigen::VectorXd q_ref_, q_previous_;
  bool has_previous_ = false;
  double target_distance_m_ = 0;
  double carried_shift_m_ = 0;
  Eigen::VectorXd last_ref_;  // the targets of the last frame solved (for the step box)
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jacp_, jacr_;  // MuJoCo's 3 × nv, row-major
  sim::SelfDistanceGradient distance_gradient_{*copy_.model()};
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_;
  Eigen::VectorXd Jd_;
  std::vector<int> active_;  // contacts of the last cost() closer than the target distance
};

ConstrainedRetarget::ConstrainedRetarget(const RetargetSetup& setup, const RetargetOptions& options)
    : problem_(std::make_unique<Problem>(setup, options)) {}
ConstrainedRetarget::~ConstrainedRetarget() = default;

int ConstrainedRetarget::variables() const { return problem_->variables(); }
const RetargetOptions& ConstrainedRetarget::options() const { return problem_->options(); }

FrameOutcome ConstrainedRetarget::solveFrame(const Eigen::VectorXd& q_ref, const Eigen::VectorXd* q_previous, double buffer_m,
                                             Eigen::VectorXd& q_out) {
  // The first frame of a run has no previous solution to start near: give it the time to settle,
  // or the following frames keep moving towards its optimum (jumps between frames).
  const int iterations = q_previous ? problem_->options().max_iterations : kFirstFrameIterationFactor * problem_->options().max_iterations;
  return problem_->solve(q_ref, q_previous, buffer_m, q_out, iterations);
}

double ConstrainedRetarget::minDistance(const Eigen::VectorXd& q) { return problem_->minDistance(q); }

bool ConstrainedRetarget::inBounds(const Eigen::VectorXd& q) const { return problem_->inBounds(q); }

bool ConstrainedRetarget::feasible(const Eigen::VectorXd& q, double buffer_m) {
  return problem_->inBounds(q) && minDistance(q) >= problem_->options().clearance_m + buffer_m;  // as given: no tolerance
}

}  // namespace mmmsim::adapt

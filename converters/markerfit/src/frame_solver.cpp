#include "frame_solver.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "ceres_solver.hpp"
#include "lm_solver.hpp"

namespace mmmsim::markerfit::detail {

namespace {
// Only kinematics, mj_comPos and Jacobians run on the solver's copy: no contacts or constraint
// rows, and a small stack (the compiled MMM asks for ~170 MB, which mj_makeData would allocate and
// clear in ~0.2 s).
void tuneForKinematics(mjModel& m) {
  m.nconmax = 0;
  m.njmax = 0;
  m.nstack = 1 << 16;
}
}  // namespace

FrameSolver::FrameSolver(const sim::Model& model, std::vector<int> site_ids, const std::vector<double>& weights,
                         double prior_weight, Solver kind)
    : copy_(model, tuneForKinematics), kind_(kind) {
  problem_.site_ids = std::move(site_ids);
  problem_.model = copy_.model();
  problem_.data = copy_.data();
  const mjModel* m = problem_.model;
  nq_ = m->nq;
  if (m->nv != nq_) throw std::invalid_argument("markerfit: the model must have only hinge and slide joints (nq == nv)");
  for (int j = 0; j < m->njnt; ++j)
    if (m->jnt_qposadr[j] != m->jnt_dofadr[j]) throw std::invalid_argument("markerfit: qpos and dof addresses differ");
  problem_.lower = Eigen::VectorXd::Constant(nq_, -std::numeric_limits<double>::infinity());
  problem_.upper = Eigen::VectorXd::Constant(nq_, std::numeric_limits<double>::infinity());
  for (int j = 0; j < m->njnt; ++j) {
    if (!m->jnt_limited[j]) continue;
    problem_.lower[m->jnt_qposadr[j]] = m->jnt_range[2 * j];
    problem_.upper[m->jnt_qposadr[j]] = m->jnt_range[2 * j + 1];
  }
  for (double w : weights) problem_.sqrt_w.push_back(std::sqrt(w));
  problem_.prior = prior_weight;
  if (kind_ == Solver::Lm)
    lm_ = std::make_unique<LmSolver>(problem_);
  else
    ceres_ = std::make_unique<CeresSolver>(problem_);
}

FrameSolver::~FrameSolver() = default;

void FrameSolver::clampToBounds(Eigen::VectorXd& q) const { q = q.cwiseMax(problem_.lower).cwiseMin(problem_.upper); }

FrameSolver::Result FrameSolver::solve(const Eigen::Matrix3Xd& targets_m, const std::vector<char>& visible,
                                       const Eigen::VectorXd& q_prior, Eigen::VectorXd& q, int max_iterations) {
  const FrameTargets frame{&targets_m, &visible, &q_prior};
  return lm_ ? lm_->solve(frame, q, max_iterations) : ceres_->solve(frame, q, max_iterations);
}

void FrameSolver::kinematics(const Eigen::VectorXd& q) {
  for (int i = 0; i < nq_; ++i) problem_.data->qpos[i] = q[i];
  mj_kinematics(problem_.model, problem_.data);
}

Eigen::Vector3d FrameSolver::sitePosition(int marker) const {
  return Eigen::Map<const Eigen::Vector3d>(problem_.data->site_xpos + 3 * problem_.site_ids[static_cast<size_t>(marker)]);
}

Eigen::Matrix3d FrameSolver::siteBodyRotation(int marker) const {
  const int body = problem_.model->site_bodyid[problem_.site_ids[static_cast<size_t>(marker)]];
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(problem_.data->xmat + 9 * body);
}

int FrameSolver::siteBodyId(int marker) const { return problem_.model->site_bodyid[problem_.site_ids[static_cast<size_t>(marker)]]; }

void FrameSolver::moveSite(int marker, const Eigen::Vector3d& delta_body_m) {
  double* p = problem_.model->site_pos + 3 * problem_.site_ids[static_cast<size_t>(marker)];
  for (int a = 0; a < 3; ++a) p[a] += delta_body_m[a];
}

Eigen::Vector3d FrameSolver::siteLocalPosition(int marker) const {
  return Eigen::Map<const Eigen::Vector3d>(problem_.model->site_pos + 3 * problem_.site_ids[static_cast<size_t>(marker)]);
}

}  // namespace mmmsim::markerfit::detail

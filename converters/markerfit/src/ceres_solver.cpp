#include "ceres_solver.hpp"

#include <ceres/ceres.h>

#include <cmath>

namespace mmmsim::markerfit::detail {
namespace {

/// The residual block of one frame; targets, visibility and prior are pointed to per solve.
class Cost : public ceres::CostFunction {
 public:
  explicit Cost(const FrameProblem& p) : p_(p) {
    set_num_residuals(3 * static_cast<int>(p_.site_ids.size()) + p_.model->nq);
    mutable_parameter_block_sizes()->push_back(p_.model->nq);
  }
  FrameTargets frame;

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    mjModel* m = p_.model;
    mjData* d = p_.data;
    const int nq = m->nq, nv = m->nv;
    const double* q = parameters[0];
    for (int i = 0; i < nq; ++i) {
      if (!std::isfinite(q[i])) return false;
      d->qpos[i] = q[i];
    }
    mj_kinematics(m, d);
    const bool want_jac = jacobians != nullptr && jacobians[0] != nullptr;
    if (want_jac) mj_comPos(m, d);
    const int n_markers = static_cast<int>(p_.site_ids.size());
    for (int k = 0; k < n_markers; ++k) {
      const int sid = p_.site_ids[static_cast<size_t>(k)];
      double* r = residuals + 3 * k;
      double* J = want_jac ? jacobians[0] + static_cast<size_t>(3 * k) * static_cast<size_t>(nv) : nullptr;
      if (!(*frame.visible)[static_cast<size_t>(k)]) {
        r[0] = r[1] = r[2] = 0.0;
        if (J) std::fill(J, J + 3 * nv, 0.0);
        continue;
      }
      const double s = p_.sqrt_w[static_cast<size_t>(k)];
      const double* p_world_site = d->site_xpos + 3 * sid;
      const auto target = frame.targets_m->col(k);
      for (int a = 0; a < 3; ++a) r[a] = s * (p_world_site[a] - target[a]);
      if (J) {
        mj_jacSite(m, d, J, nullptr, sid);
        for (int c = 0; c < 3 * nv; ++c) J[c] *= s;
      }
    }
    double* r_prior = residuals + 3 * n_markers;
    for (int i = 0; i < nq; ++i) r_prior[i] = p_.prior * (q[i] - (*frame.q_prior)[i]);
    if (want_jac) {
      double* J = jacobians[0] + static_cast<size_t>(3 * n_markers) * static_cast<size_t>(nv);
      std::fill(J, J + static_cast<size_t>(nq) * static_cast<size_t>(nv), 0.0);
      for (int i = 0; i < nq; ++i) J[static_cast<size_t>(i) * static_cast<size_t>(nv) + static_cast<size_t>(i)] = p_.prior;
    }
    return true;
  }

 private:
  const FrameProblem& p_;
};

ceres::Problem::Options problemOptions() {
  ceres::Problem::Options o;
  o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
  return o;
}

}  // namespace

struct CeresSolver::Impl {
  const FrameProblem& p;
  Cost cost;
  ceres::Problem problem;
  ceres::Solver::Options options;
  Eigen::VectorXd params;
  explicit Impl(const FrameProblem& problem_in) : p(problem_in), cost(problem_in), problem(problemOptions()) {}
};

CeresSolver::CeresSolver(const FrameProblem& p) : impl_(std::make_unique<Impl>(p)) {
  const int nq = p.model->nq;
  impl_->params = Eigen::VectorXd::Zero(nq);
  impl_->problem.AddResidualBlock(&impl_->cost, nullptr, impl_->params.data());
  for (int i = 0; i < nq; ++i) {
    if (std::isfinite(p.lower[i])) impl_->problem.SetParameterLowerBound(impl_->params.data(), i, p.lower[i]);
    if (std::isfinite(p.upper[i])) impl_->problem.SetParameterUpperBound(impl_->params.data(), i, p.upper[i]);
  }
  auto& o = impl_->options;
  o.linear_solver_type = ceres::DENSE_QR;
  o.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
  o.logging_type = ceres::SILENT;
  o.minimizer_progress_to_stdout = false;
  o.num_threads = 1;
  o.function_tolerance = 1e-5;
  o.gradient_tolerance = 1e-9;
  o.parameter_tolerance = 1e-5;
}

CeresSolver::~CeresSolver() = default;

SolveResult CeresSolver::solve(const FrameTargets& frame, Eigen::VectorXd& q, int max_iterations) {
  impl_->cost.frame = frame;
  impl_->params = q.cwiseMax(impl_->p.lower).cwiseMin(impl_->p.upper);
  impl_->options.max_num_iterations = max_iterations;
  ceres::Solver::Summary summary;
  ceres::Solve(impl_->options, &impl_->problem, &summary);
  q = impl_->params;
  SolveResult r;
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  return r;
}

}  // namespace mmmsim::markerfit::detail

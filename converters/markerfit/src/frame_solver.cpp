#include "frame_solver.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <limits>
#include <stdexcept>

namespace mmmsim::markerfit::detail {

/// The residual block of one frame; the targets and visibility are pointed to by the solver.
class FrameSolver::Cost : public ceres::CostFunction {
 public:
  Cost(mjModel* m, mjData* d, const std::vector<int>& site_ids, std::vector<double> sqrt_w, double sqrt_prior)
      : m_(m), d_(d), site_ids_(site_ids), sqrt_w_(std::move(sqrt_w)), sqrt_prior_(sqrt_prior) {
    set_num_residuals(3 * static_cast<int>(site_ids_.size()) + m->nq);
    mutable_parameter_block_sizes()->push_back(m->nq);
  }
  const Eigen::Matrix3Xd* targets = nullptr;
  const std::vector<char>* visible = nullptr;
  const Eigen::VectorXd* q_prior = nullptr;

  bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    const int nq = m_->nq, nv = m_->nv;
    const double* q = parameters[0];
    for (int i = 0; i < nq; ++i) {
      if (!std::isfinite(q[i])) return false;
      d_->qpos[i] = q[i];
    }
    mj_kinematics(m_, d_);
    const bool want_jac = jacobians != nullptr && jacobians[0] != nullptr;
    if (want_jac) mj_comPos(m_, d_);
    const int n_markers = static_cast<int>(site_ids_.size());
    for (int k = 0; k < n_markers; ++k) {
      const int sid = site_ids_[static_cast<size_t>(k)];
      double* r = residuals + 3 * k;
      double* J = want_jac ? jacobians[0] + static_cast<size_t>(3 * k) * static_cast<size_t>(nv) : nullptr;
      if (!(*visible)[static_cast<size_t>(k)]) {
        r[0] = r[1] = r[2] = 0.0;
        if (J) std::fill(J, J + 3 * nv, 0.0);
        continue;
      }
      const double s = sqrt_w_[static_cast<size_t>(k)];
      const double* p = d_->site_xpos + 3 * sid;
      const auto target = targets->col(k);
      for (int a = 0; a < 3; ++a) r[a] = s * (p[a] - target[a]);
      if (J) {
        mj_jacSite(m_, d_, J, nullptr, sid);
        for (int c = 0; c < 3 * nv; ++c) J[c] *= s;
      }
    }
    double* r_prior = residuals + 3 * n_markers;
    for (int i = 0; i < nq; ++i) r_prior[i] = sqrt_prior_ * (q[i] - (*q_prior)[i]);
    if (want_jac) {
      double* J = jacobians[0] + static_cast<size_t>(3 * n_markers) * static_cast<size_t>(nv);
      std::fill(J, J + static_cast<size_t>(nq) * static_cast<size_t>(nv), 0.0);
      for (int i = 0; i < nq; ++i) J[static_cast<size_t>(i) * static_cast<size_t>(nv) + static_cast<size_t>(i)] = sqrt_prior_;
    }
    return true;
  }

 private:
  mjModel* m_;
  mjData* d_;
  const std::vector<int>& site_ids_;
  std::vector<double> sqrt_w_;
  double sqrt_prior_;
};

struct FrameSolver::Impl {
  std::unique_ptr<Cost> cost;
  ceres::Problem problem;
  ceres::Solver::Options options;
  Eigen::VectorXd params;
  Impl() : problem(problemOptions()) {}
  static ceres::Problem::Options problemOptions() {
    ceres::Problem::Options o;
    o.cost_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
    return o;
  }
};

FrameSolver::FrameSolver(const sim::Model& model, std::vector<int> site_ids, std::vector<double> weights, double prior_weight)
    : site_ids_(std::move(site_ids)) {
  model_ = mj_copyModel(nullptr, model.get());
  if (!model_) throw std::runtime_error("markerfit: mj_copyModel failed");
  data_ = mj_makeData(model_);
  nq_ = model_->nq;
  if (model_->nv != nq_) throw std::invalid_argument("markerfit: the model must have only hinge and slide joints (nq == nv)");
  for (int j = 0; j < model_->njnt; ++j)
    if (model_->jnt_qposadr[j] != model_->jnt_dofadr[j]) throw std::invalid_argument("markerfit: qpos and dof addresses differ");
  lower_ = Eigen::VectorXd::Constant(nq_, -std::numeric_limits<double>::infinity());
  upper_ = Eigen::VectorXd::Constant(nq_, std::numeric_limits<double>::infinity());
  for (int j = 0; j < model_->njnt; ++j) {
    if (!model_->jnt_limited[j]) continue;
    lower_[model_->jnt_qposadr[j]] = model_->jnt_range[2 * j];
    upper_[model_->jnt_qposadr[j]] = model_->jnt_range[2 * j + 1];
  }
  std::vector<double> sqrt_w;
  for (double w : weights) sqrt_w.push_back(std::sqrt(w));
  impl_ = std::make_unique<Impl>();
  impl_->cost = std::make_unique<Cost>(model_, data_, site_ids_, sqrt_w, prior_weight);
  impl_->params = Eigen::VectorXd::Zero(nq_);
  impl_->problem.AddResidualBlock(impl_->cost.get(), nullptr, impl_->params.data());
  for (int i = 0; i < nq_; ++i) {
    if (std::isfinite(lower_[i])) impl_->problem.SetParameterLowerBound(impl_->params.data(), i, lower_[i]);
    if (std::isfinite(upper_[i])) impl_->problem.SetParameterUpperBound(impl_->params.data(), i, upper_[i]);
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

FrameSolver::~FrameSolver() {
  impl_.reset();
  if (data_) mj_deleteData(data_);
  if (model_) mj_deleteModel(model_);
}

void FrameSolver::clampToBounds(Eigen::VectorXd& q) const { q = q.cwiseMax(lower_).cwiseMin(upper_); }

FrameSolver::Result FrameSolver::solve(const Eigen::Matrix3Xd& targets_m, const std::vector<char>& visible,
                                       const Eigen::VectorXd& q_prior, Eigen::VectorXd& q, int max_iterations) {
  Cost& cost = *impl_->cost;
  cost.targets = &targets_m;
  cost.visible = &visible;
  cost.q_prior = &q_prior;
  impl_->params = q;
  clampToBounds(impl_->params);
  impl_->options.max_num_iterations = max_iterations;
  ceres::Solver::Summary summary;
  ceres::Solve(impl_->options, &impl_->problem, &summary);
  q = impl_->params;
  Result r;
  r.iterations = static_cast<int>(summary.iterations.size()) - 1;
  r.converged = summary.termination_type == ceres::CONVERGENCE;
  return r;
}

void FrameSolver::kinematics(const Eigen::VectorXd& q) {
  for (int i = 0; i < nq_; ++i) data_->qpos[i] = q[i];
  mj_kinematics(model_, data_);
}

Eigen::Vector3d FrameSolver::sitePosition(int marker) const {
  return Eigen::Map<const Eigen::Vector3d>(data_->site_xpos + 3 * site_ids_[static_cast<size_t>(marker)]);
}

Eigen::Matrix3d FrameSolver::siteBodyRotation(int marker) const {
  const int body = model_->site_bodyid[site_ids_[static_cast<size_t>(marker)]];
  return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
}

void FrameSolver::moveSite(int marker, const Eigen::Vector3d& delta_body_m) {
  double* p = model_->site_pos + 3 * site_ids_[static_cast<size_t>(marker)];
  for (int a = 0; a < 3; ++a) p[a] += delta_body_m[a];
}

Eigen::Vector3d FrameSolver::siteLocalPosition(int marker) const {
  return Eigen::Map<const Eigen::Vector3d>(model_->site_pos + 3 * site_ids_[static_cast<size_t>(marker)]);
}

}  // namespace mmmsim::markerfit::detail

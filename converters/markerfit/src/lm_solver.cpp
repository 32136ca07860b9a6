#include "lm_solver.hpp"

#include <stdexcept>

namespace mmmsim::markerfit::detail {
namespace {
const FrameProblem& requireMmmSize(const FrameProblem& p) {
  if (p.model->nq != LmSolver::kDof || p.model->nv != LmSolver::kDof)
    throw std::invalid_argument("markerfit LM solver: the model must have 52 hinge/slide DoF");
  return p;
}
}  // namespace

LmSolver::MarkerProblem::MarkerProblem(const FrameProblem& p) : p_(requireMmmSize(p)) {
  const mjModel* m = p_.model;
  // The DoF that move marker k: walk dof_parentid from the last DoF of the nearest body (the
  // site's body or an ancestor) that has DoF, as mj_jac does.
  for (int sid : p_.site_ids) {
    std::array<int, kDof> chain{};
    int length = 0;
    int body = m->site_bodyid[sid];
    while (body > 0 && m->body_dofnum[body] == 0) body = m->body_parentid[body];
    for (int dof = body > 0 ? m->body_dofadr[body] + m->body_dofnum[body] - 1 : -1; dof >= 0; dof = m->dof_parentid[dof])
      chain[static_cast<size_t>(length++)] = dof;
    chain_.push_back(chain);
    chain_length_.push_back(length);
  }
}

double LmSolver::MarkerProblem::cost(const Vec& q) {
  mjModel* m = p_.model;
  mjData* d = p_.data;
  for (int i = 0; i < kDof; ++i) d->qpos[i] = q[i];
  mj_kinematics(m, d);
  double cost = 0.0;
  const auto& visible = *frame_->visible;
  for (size_t k = 0; k < p_.site_ids.size(); ++k) {
    if (!visible[k]) continue;
    const Eigen::Map<const Eigen::Vector3d> p_world_site(d->site_xpos + 3 * p_.site_ids[k]);
    cost += p_.sqrt_w[k] * p_.sqrt_w[k] * (p_world_site - frame_->targets_m->col(static_cast<long>(k))).squaredNorm();
  }
  cost += p_.prior * p_.prior * (q - q_prior_).squaredNorm();
  return 0.5 * cost;
}

void LmSolver::MarkerProblem::normalEquations(const Vec& q, Mat& H, Vec& g) {
  mjModel* m = p_.model;
  mjData* d = p_.data;
  mj_comPos(m, d);
  const double prior2 = p_.prior * p_.prior;
  H.setZero();
  H.diagonal().setConstant(prior2);
  g = prior2 * (q - q_prior_);
  const auto& visible = *frame_->visible;
  std::array<double, 3 * kDof> jc;  // √w·J restricted to the chain, 3 × length, column-major
  for (size_t k = 0; k < p_.site_ids.size(); ++k) {
    if (!visible[k]) continue;
    const int sid = p_.site_ids[k];
    mj_jacSite(m, d, jac_.data(), nullptr, sid);
    const double s = p_.sqrt_w[k];
    const Eigen::Map<const Eigen::Vector3d> p_world_site(d->site_xpos + 3 * sid);
    const Eigen::Vector3d e = s * (p_world_site - frame_->targets_m->col(static_cast<long>(k)));
    const int length = chain_length_[k];
    const auto& chain = chain_[k];
    for (int a = 0; a < length; ++a) {
      const int dof = chain[static_cast<size_t>(a)];
      for (int r = 0; r < 3; ++r) jc[static_cast<size_t>(3 * a + r)] = s * jac_[static_cast<size_t>(r * kDof + dof)];
    }
    for (int a = 0; a < length; ++a) {
      const double* ja = jc.data() + 3 * a;
      const int da = chain[static_cast<size_t>(a)];
      g[da] += ja[0] * e[0] + ja[1] * e[1] + ja[2] * e[2];
      for (int b = 0; b <= a; ++b) {
        const double* jb = jc.data() + 3 * b;
        const int db = chain[static_cast<size_t>(b)];
        const double h = ja[0] * jb[0] + ja[1] * jb[1] + ja[2] * jb[2];
        // Accumulate into the lower triangle (row ≥ column).
        if (da >= db) H(da, db) += h;
        else H(db, da) += h;
      }
    }
  }
  for (int c = 0; c < kDof; ++c)
    for (int r = c + 1; r < kDof; ++r) H(c, r) = H(r, c);
}

LmSolver::LmSolver(const FrameProblem& p, LmSettings settings) : problem_(p), lm_(p.lower, p.upper, settings) {}

SolveResult LmSolver::solve(const FrameTargets& frame, Eigen::VectorXd& q_inout, int max_iterations) {
  problem_.setFrame(frame, *frame.q_prior);
  q_ = q_inout;
  const solve::LmResult r = lm_.solve(problem_, q_, max_iterations);
  q_inout = q_;
  return {r.iterations, r.converged};
}

}  // namespace mmmsim::markerfit::detail

#include "lm_solver.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace mmmsim::markerfit::detail {

LmSolver::LmSolver(const FrameProblem& p, LmSettings settings) : p_(p), settings_(settings) {
  const mjModel* m = p_.model;
  if (m->nq != kDof || m->nv != kDof) throw std::invalid_argument("markerfit LM solver: the model must have 52 hinge/slide DoF");
  lower_ = p_.lower;
  upper_ = p_.upper;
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

double LmSolver::evaluate(const Vec& q, const FrameTargets& frame) {
  mjModel* m = p_.model;
  mjData* d = p_.data;
  for (int i = 0; i < kDof; ++i) d->qpos[i] = q[i];
  mj_kinematics(m, d);
  double cost = 0.0;
  const auto& visible = *frame.visible;
  for (size_t k = 0; k < p_.site_ids.size(); ++k) {
    if (!visible[k]) continue;
    const Eigen::Map<const Eigen::Vector3d> p_world_site(d->site_xpos + 3 * p_.site_ids[k]);
    cost += p_.sqrt_w[k] * p_.sqrt_w[k] * (p_world_site - frame.targets_m->col(static_cast<long>(k))).squaredNorm();
  }
  cost += p_.prior * p_.prior * (q - q_prior_).squaredNorm();
  return 0.5 * cost;
}

void LmSolver::linearise(const Vec& q, const FrameTargets& frame) {
  mjModel* m = p_.model;
  mjData* d = p_.data;
  mj_comPos(m, d);
  const double prior2 = p_.prior * p_.prior;
  H_.setZero();
  H_.diagonal().setConstant(prior2);
  g_ = prior2 * (q - q_prior_);
  const auto& visible = *frame.visible;
  std::array<double, 3 * kDof> jc;  // √w·J restricted to the chain, 3 × length, column-major
  for (size_t k = 0; k < p_.site_ids.size(); ++k) {
    if (!visible[k]) continue;
    const int sid = p_.site_ids[k];
    mj_jacSite(m, d, jac_.data(), nullptr, sid);
    const double s = p_.sqrt_w[k];
    const Eigen::Map<const Eigen::Vector3d> p_world_site(d->site_xpos + 3 * sid);
    const Eigen::Vector3d e = s * (p_world_site - frame.targets_m->col(static_cast<long>(k)));
    const int length = chain_length_[k];
    const auto& chain = chain_[k];
    for (int a = 0; a < length; ++a) {
      const int dof = chain[static_cast<size_t>(a)];
      for (int r = 0; r < 3; ++r) jc[static_cast<size_t>(3 * a + r)] = s * jac_[static_cast<size_t>(r * kDof + dof)];
    }
    for (int a = 0; a < length; ++a) {
      const double* ja = jc.data() + 3 * a;
      const int da = chain[static_cast<size_t>(a)];
      g_[da] += ja[0] * e[0] + ja[1] * e[1] + ja[2] * e[2];
      for (int b = 0; b <= a; ++b) {
        const double* jb = jc.data() + 3 * b;
        const int db = chain[static_cast<size_t>(b)];
        const double h = ja[0] * jb[0] + ja[1] * jb[1] + ja[2] * jb[2];
        // Accumulate into the lower triangle (row ≥ column).
        if (da >= db) H_(da, db) += h;
        else H_(db, da) += h;
      }
    }
  }
  for (int c = 0; c < kDof; ++c)
    for (int r = c + 1; r < kDof; ++r) H_(c, r) = H_(r, c);
}

bool LmSolver::computeStep(double mu, const std::array<char, kDof>& held) {
  // Fixed DoF: the held ones (displacement 0) and those a previous round found to cross a bound
  // (displacement to the bound). The free DoF solve the damped system given those displacements,
  // compacted to a free × free system.
  std::array<char, kDof> fixed = held;
  std::array<int, kDof> free_dof;
  Vec displacement = Vec::Zero();
  step_.setZero();
  for (int round = 0; round < kMaxBoundRounds; ++round) {
    int n_free = 0;
    for (int i = 0; i < kDof; ++i)
      if (!fixed[static_cast<size_t>(i)]) free_dof[static_cast<size_t>(n_free++)] = i;
    if (n_free == 0) break;
    A_free_.resize(n_free, n_free);
    rhs_free_.resize(n_free);
    for (int a = 0; a < n_free; ++a) {
      const int i = free_dof[static_cast<size_t>(a)];
      for (int b = a; b < n_free; ++b) A_free_(b, a) = H_(free_dof[static_cast<size_t>(b)], i);  // lower triangle
      A_free_(a, a) += mu * H_(i, i);
      double r = -g_[i];
      if (round > 0)
        for (int j = 0; j < kDof; ++j)
          if (displacement[j] != 0.0) r -= H_(i, j) * displacement[j];
      rhs_free_[a] = r;
    }
    llt_.compute(A_free_);
    if (llt_.info() != Eigen::Success) return false;
    llt_.solveInPlace(rhs_free_);
    bool crossed = false;
    step_ = displacement;
    for (int a = 0; a < n_free; ++a) {
      const int i = free_dof[static_cast<size_t>(a)];
      step_[i] = rhs_free_[a];
      const double target = q_[i] + step_[i];
      if (target < lower_[i] || target > upper_[i]) {
        fixed[static_cast<size_t>(i)] = 1;
        displacement[i] = (target < lower_[i] ? lower_[i] : upper_[i]) - q_[i];
        crossed = true;
      }
    }
    if (!crossed) break;
  }
  return true;
}

SolveResult LmSolver::solve(const FrameTargets& frame, Eigen::VectorXd& q_inout, int max_iterations) {
  for (int i = 0; i < kDof; ++i) {
    q_[i] = std::clamp(q_inout[i], lower_[i], upper_[i]);
    q_prior_[i] = (*frame.q_prior)[i];
  }
  SolveResult result;
  double cost = evaluate(q_, frame);
  linearise(q_, frame);
  double mu = settings_.initial_damping, nu = 2.0;
  std::array<char, kDof> held{};
  bool fresh = true;  // H_, g_ belong to q_ and the active set must be recomputed
  while (result.iterations < max_iterations) {
    if (fresh) {
      double g_free = 0.0;
      for (int i = 0; i < kDof; ++i) {
        held[static_cast<size_t>(i)] = (q_[i] <= lower_[i] && g_[i] > 0.0) || (q_[i] >= upper_[i] && g_[i] < 0.0);
        if (!held[static_cast<size_t>(i)]) g_free = std::max(g_free, std::abs(g_[i]));
      }
      if (g_free < settings_.gradient_tolerance) {
        result.converged = true;
        break;
      }
      fresh = false;
    }
    ++result.iterations;
    if (!computeStep(mu, held)) {
      mu *= nu, nu *= 2.0;
      continue;
    }
    q_try_ = (q_ + step_).cwiseMax(lower_).cwiseMin(upper_);
    step_ = q_try_ - q_;
    const double predicted = -(g_.dot(step_) + 0.5 * step_.dot(H_ * step_));
    const double cost_try = evaluate(q_try_, frame);
    const double gain = predicted > 0.0 ? (cost - cost_try) / predicted : -1.0;
    if (gain > 0.0 && std::isfinite(cost_try)) {
      const double decrease = cost - cost_try;
      q_ = q_try_;
      cost = cost_try;
      mu *= std::max(1.0 / 3.0, 1.0 - std::pow(2.0 * gain - 1.0, 3));
      nu = 2.0;
      if (step_.cwiseAbs().maxCoeff() < settings_.step_tolerance || decrease < settings_.cost_tolerance * (cost + decrease)) {
        result.converged = true;
        break;
      }
      linearise(q_, frame);  // the data holds the kinematics of q_try_ == q_
      fresh = true;
    } else {
      if (step_.cwiseAbs().maxCoeff() < settings_.step_tolerance) {
        result.converged = true;  // no step that lowers the cost is left
        break;
      }
      mu *= nu, nu *= 2.0;
      if (mu > 1e12) break;
    }
  }
  for (int i = 0; i < kDof; ++i) q_inout[i] = q_[i];
  return result;
}

}  // namespace mmmsim::markerfit::detail

#include "mmmsim/validate/nnls.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <vector>

namespace mmmsim::validate {
namespace {

/// Solves Q_PP z_P = c_P on the passive set P (z = 0 elsewhere).
Eigen::VectorXd solveOnSet(const Eigen::MatrixXd& Q, const Eigen::VectorXd& c, const std::vector<int>& P) {
  const int n = static_cast<int>(P.size());
  Eigen::MatrixXd Qp(n, n);
  Eigen::VectorXd cp(n);
  for (int i = 0; i < n; ++i) {
    cp[i] = c[P[i]];
    for (int j = 0; j < n; ++j) Qp(i, j) = Q(P[i], P[j]);
  }
  Eigen::VectorXd z = Eigen::VectorXd::Zero(Q.rows());
  if (n == 0) return z;
  // Semi-definite without a ridge: LDLT with pivoting copes; a dependent column gets ~0.
  const Eigen::VectorXd zp = Qp.ldlt().solve(cp);
  for (int i = 0; i < n; ++i) z[P[i]] = zp[i];
  return z;
}

}  // namespace

NnlsResult nonNegativeLeastSquares(const Eigen::MatrixXd& A, const Eigen::VectorXd& b, double ridge) {
  const int n = static_cast<int>(A.cols());
  NnlsResult r;
  // The unconstrained minimiser; with a ridge and fewer rows than unknowns (the contact problem: 6
  // rows, dozens of unknowns) through the small system: (AᵀA + rI)⁻¹Aᵀ = Aᵀ(AAᵀ + rI)⁻¹.
  Eigen::VectorXd z_all;
  if (ridge > 0 && A.rows() < n) {
    Eigen::MatrixXd AAt = A * A.transpose();
    AAt.diagonal().array() += ridge;
    z_all = A.transpose() * AAt.ldlt().solve(b);
    if (z_all.minCoeff() > 0) {  // already feasible: the gradient vanishes everywhere
      r.x = z_all;
      r.converged = true;
      return r;
    }
  }
  Eigen::MatrixXd Q = A.transpose() * A;
  Q.diagonal().array() += ridge;
  const Eigen::VectorXd c = A.transpose() * b;
  const double tol = 1e-10 * (c.cwiseAbs().maxCoeff() + 1e-300);  // on the gradient, in c's units
  r.x = Eigen::VectorXd::Zero(n);
  std::vector<char> passive(static_cast<size_t>(n), 0);
  auto passiveSet = [&] {
    std::vector<int> P;
    for (int i = 0; i < n; ++i)
      if (passive[static_cast<size_t>(i)]) P.push_back(i);
    return P;
  };
  // Warm start: x = the unconstrained minimiser's positive entries, free; the rest bound at 0
  // (feasible and in the span of the free set, which is all the inner loop needs).
  {
    std::vector<int> all(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) all[static_cast<size_t>(i)] = i;
    const Eigen::VectorXd z = z_all.size() ? z_all : solveOnSet(Q, c, all);
    for (int i = 0; i < n; ++i) {
      passive[static_cast<size_t>(i)] = z[i] > 0;
      r.x[i] = std::max(z[i], 0.0);
    }
  }
  const int cap = 3 * n + 30;
  // The inner loop from a feasible x (> 0 on the free set, 0 elsewhere): move towards the minimiser
  // z on the free set, stopping where an entry reaches 0 and binding it, until z itself is
  // feasible. Each step lowers the (convex) objective.
  auto restore = [&] {
    for (;;) {
      const Eigen::VectorXd z = solveOnSet(Q, c, passiveSet());
      double alpha = 1;
      int blocking = -1;
      for (int i = 0; i < n; ++i)
        if (passive[static_cast<size_t>(i)] && z[i] <= 0) {
          const double a = r.x[i] / std::max(r.x[i] - z[i], 1e-300);
          if (a < alpha || blocking < 0) alpha = std::min(alpha, a), blocking = i;
        }
      if (blocking < 0) {
        r.x = z;
        return;
      }
      r.x += alpha * (z - r.x);
      r.x[blocking] = 0;
      for (int i = 0; i < n; ++i)
        if (passive[static_cast<size_t>(i)] && r.x[i] <= 0) passive[static_cast<size_t>(i)] = 0, r.x[i] = 0;
      if (++r.iterations > cap) return;
    }
  };
  restore();
  while (r.iterations <= cap) {
    // KKT: the gradient of −½·objective must be ≤ 0 on every bound variable.
    const Eigen::VectorXd w = c - Q * r.x;
    int best = -1;
    for (int i = 0; i < n; ++i)
      if (!passive[static_cast<size_t>(i)] && w[i] > tol && (best < 0 || w[i] > w[best])) best = i;
    if (best < 0) {
      r.converged = true;
      break;
    }
    passive[static_cast<size_t>(best)] = 1;
    ++r.iterations;
    restore();
  }
  r.x = r.x.cwiseMax(0.0);
  return r;
}

}  // namespace mmmsim::validate

#pragma once
// LDLᵀ of a symmetric positive-definite pentadiagonal matrix (bandwidth 2), O(n) to factor and to
// solve, no allocation after resize. Used by the keep-mode smoother's ADMM (one joint's
// positions: identity + weighted first- and second-difference normal matrices).
#include <vector>

namespace mmmsim::adapt::detail {

class PentadiagonalLdlt {
 public:
  /// d0[k] = M(k,k), d1[k] = M(k,k+1), d2[k] = M(k,k+2); n = d0.size(). Pivots must stay > 0.
  void factor(const std::vector<double>& d0, const std::vector<double>& d1, const std::vector<double>& d2) {
    const int n = static_cast<int>(d0.size());
    diag_.assign(n, 0.0);
    l1_.assign(n + 1, 0.0);  // l1_[k] = L(k, k−1)
    l2_.assign(n + 2, 0.0);  // l2_[k] = L(k, k−2)
    for (int k = 0; k < n; ++k) {
      double d = d0[k];
      if (k >= 1) d -= l1_[k] * l1_[k] * diag_[k - 1];
      if (k >= 2) d -= l2_[k] * l2_[k] * diag_[k - 2];
      diag_[k] = d;
      if (k + 2 < n) l2_[k + 2] = d2[k] / d;
      if (k + 1 < n) l1_[k + 1] = (d1[k] - (k >= 1 ? l2_[k + 1] * l1_[k] * diag_[k - 1] : 0.0)) / d;
    }
  }

  /// Solves M x = b in place.
  void solve(std::vector<double>& b) const {
    const int n = static_cast<int>(diag_.size());
    for (int k = 1; k < n; ++k) b[k] -= l1_[k] * b[k - 1] + (k >= 2 ? l2_[k] * b[k - 2] : 0.0);
    for (int k = 0; k < n; ++k) b[k] /= diag_[k];
    for (int k = n - 2; k >= 0; --k) b[k] -= l1_[k + 1] * b[k + 1] + (k + 2 < n ? l2_[k + 2] * b[k + 2] : 0.0);
  }

 private:
  std::vector<double> diag_, l1_, l2_;
};

}  // namespace mmmsim::adapt::detail

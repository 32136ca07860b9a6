// The corrected CoM path by sparse least squares with one-sided polygon terms (see com_path.hpp).
#include "com_path.hpp"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>
#include <algorithm>
#include <cmath>

namespace mmmsim::converters::robot_retarget_detail {
namespace {

constexpr double kGravity_m_s2 = 9.81;

/// Second-difference weights of frame k (interior; non-uniform spacing): ẍ_k ≈ a·x_{k−1} + b·x_k + c·x_{k+1}.
Eigen::Vector3d secondDifference(const std::vector<double>& t_s, size_t k) {
  const double h1 = std::max(t_s[k] - t_s[k - 1], 1e-6), h2 = std::max(t_s[k + 1] - t_s[k], 1e-6);
  const double s = 2.0 / (h1 + h2);
  return Eigen::Vector3d(s / h1, -s / h1 - s / h2, s / h2);
}

/// Normal equations of weighted residual rows r = a·x − y over the 2F variables (x_k, y_k interleaved).
struct Normal {
  std::vector<Eigen::Triplet<double>> H;
  Eigen::VectorXd g;
  void add(const std::vector<std::pair<int, double>>& a, double y, double w) {
    for (const auto& [i, ai] : a) {
      for (const auto& [j, aj] : a) H.emplace_back(i, j, w * ai * aj);
      g[i] += w * ai * y;
    }
  }
};

}  // namespace

std::vector<Eigen::Vector2d> cartTableZmp(const std::vector<double>& t_s, const std::vector<Eigen::Vector2d>& c,
                                          const std::vector<double>& h) {
  const size_t n = c.size();
  std::vector<Eigen::Vector2d> p(c);
  if (n < 3) return p;
  std::vector<Eigen::Vector2d> acc(n, Eigen::Vector2d::Zero());
  for (size_t k = 1; k + 1 < n; ++k) {
    const Eigen::Vector3d d = secondDifference(t_s, k);
    acc[k] = d[0] * c[k - 1] + d[1] * c[k] + d[2] * c[k + 1];
  }
  acc[0] = acc[1], acc[n - 1] = acc[n - 2];
  for (size_t k = 0; k < n; ++k) p[k] = c[k] - h[k] / kGravity_m_s2 * acc[k];
  return p;
}

std::vector<Eigen::Vector2d> planComShift(const ComPathInput& in, const ComPathSettings& s) {
  const int n = static_cast<int>(in.com_xy_m.size());
  std::vector<Eigen::Vector2d> shift(static_cast<size_t>(n), Eigen::Vector2d::Zero());
  if (n == 0) return shift;
  auto var = [](int k, int axis) { return 2 * k + axis; };
  for (int round = 0; round < s.max_rounds; ++round) {
    std::vector<Eigen::Vector2d> c(static_cast<size_t>(n));
    for (int k = 0; k < n; ++k) c[static_cast<size_t>(k)] = in.com_xy_m[static_cast<size_t>(k)] + shift[static_cast<size_t>(k)];
    const std::vector<Eigen::Vector2d> zmp = cartTableZmp(in.t_s, c, in.com_height_m);
    Normal ne;
    ne.g = Eigen::VectorXd::Zero(2 * n);
    int active = 0;
    for (int k = 0; k < n; ++k) {
      for (int a = 0; a < 2; ++a) ne.add({{var(k, a), 1.0}}, 0.0, 1.0);
      const bool interior = k > 0 && k + 1 < n;
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      if (interior) {
        d = secondDifference(in.t_s, static_cast<size_t>(k));
        // the whole path's acceleration (a CoM moves smoothly; this also smooths the first pass's jumps)
        const Eigen::Vector2d acc0 = d[0] * in.com_xy_m[static_cast<size_t>(k - 1)] + d[1] * in.com_xy_m[static_cast<size_t>(k)] +
                                     d[2] * in.com_xy_m[static_cast<size_t>(k + 1)];
        for (int a = 0; a < 2; ++a)
          ne.add({{var(k - 1, a), d[0]}, {var(k, a), d[1]}, {var(k + 1, a), d[2]}}, -acc0[a], s.acc_weight_s4);
      }
      const SupportPolygon& poly = in.support[static_cast<size_t>(k)];
      const Eigen::Vector2d& c0 = in.com_xy_m[static_cast<size_t>(k)];
      for (size_t e = 0; e < poly.normals.size(); ++e) {
        const Eigen::Vector2d& nrm = poly.normals[e];
        // static: n·(c0 + Δ) ≤ b − m  →  residual n·Δ − (b − m − n·c0) when violated
        if (nrm.dot(c[static_cast<size_t>(k)]) > poly.offsets[e] - s.static_margin_m) {
          ne.add({{var(k, 0), nrm.x()}, {var(k, 1), nrm.y()}}, poly.offsets[e] - s.static_margin_m - nrm.dot(c0), s.static_weight);
          ++active;
        }
        // dynamic: n·(c − h/g·c̈) ≤ b − m_zmp, linear in Δ (the human's own c̈ is a constant)
        if (interior && nrm.dot(zmp[static_cast<size_t>(k)]) > poly.offsets[e] - s.zmp_margin_m) {
          const double h_g = in.com_height_m[static_cast<size_t>(k)] / kGravity_m_s2;
          const Eigen::Vector2d& cm = in.com_xy_m[static_cast<size_t>(k - 1)];
          const Eigen::Vector2d& cp = in.com_xy_m[static_cast<size_t>(k + 1)];
          const Eigen::Vector2d zmp0 = c0 - h_g * (d[0] * cm + d[1] * c0 + d[2] * cp);
          std::vector<std::pair<int, double>> row;
          for (int a = 0; a < 2; ++a) {
            row.push_back({var(k - 1, a), -h_g * d[0] * nrm[a]});
            row.push_back({var(k, a), (1.0 - h_g * d[1]) * nrm[a]});
            row.push_back({var(k + 1, a), -h_g * d[2] * nrm[a]});
          }
          ne.add(row, poly.offsets[e] - s.zmp_margin_m - nrm.dot(zmp0), s.zmp_weight);
          ++active;
        }
      }
    }
    Eigen::SparseMatrix<double> H(2 * n, 2 * n);
    H.setFromTriplets(ne.H.begin(), ne.H.end());
    Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(H);
    const Eigen::VectorXd x = ldlt.solve(ne.g);
    double change = 0;
    for (int k = 0; k < n; ++k) {
      const Eigen::Vector2d next(x[var(k, 0)], x[var(k, 1)]);
      change = std::max(change, (next - shift[static_cast<size_t>(k)]).cwiseAbs().maxCoeff());
      shift[static_cast<size_t>(k)] = next;
    }
    if (active == 0 || change < 1e-5) break;
  }
  return shift;
}

}  // namespace mmmsim::converters::robot_retarget_detail

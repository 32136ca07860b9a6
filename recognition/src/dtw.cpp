// Banded DTW, its path, envelopes and LB_Keogh (see dtw.hpp).
#include "mmmsim/recognition/dtw.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace mmmsim::recognition {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

inline double frameCost(const double* a, const double* b, const double* w, Eigen::Index dims) {
  double sum = 0;
  for (Eigen::Index d = 0; d < dims; ++d) {
    const double e = a[d] - b[d];
    sum += w[d] * e * e;
  }
  return sum;
}

void checkSizes(const FrameMatrix& a, const FrameMatrix& b) {
  if (a.rows() != b.rows() || a.cols() != b.cols() || a.rows() == 0)
    throw std::invalid_argument("dtw: trajectories must be non-empty and of the same size");
}

}  // namespace

Envelope envelope(const FrameMatrix& values, int band) {
  Envelope e{values, values};
  const Eigen::Index n = values.rows();
  for (Eigen::Index i = 0; i < n; ++i) {
    const Eigen::Index lo = std::max<Eigen::Index>(0, i - band), hi = std::min<Eigen::Index>(n - 1, i + band);
    for (Eigen::Index j = lo; j <= hi; ++j) {
      e.upper.row(i) = e.upper.row(i).cwiseMax(values.row(j));
      e.lower.row(i) = e.lower.row(i).cwiseMin(values.row(j));
    }
  }
  return e;
}

double lbKeogh(const FrameMatrix& query, const Envelope& env, const double* w, double abandon_above) {
  const Eigen::Index n = query.rows(), dims = query.cols();
  double sum = 0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double* q = query.row(i).data();
    const double* u = env.upper.row(i).data();
    const double* l = env.lower.row(i).data();
    double row = 0;
    for (Eigen::Index d = 0; d < dims; ++d) {
      // Branch-free (at most one of the two is non-zero), so the loop vectorises.
      const double e = std::max(q[d] - u[d], 0.0) + std::max(l[d] - q[d], 0.0);
      row += w[d] * e * e;
    }
    sum += row;
    if (sum > abandon_above) return sum;
  }
  return sum;
}

double dtw(const FrameMatrix& a, const FrameMatrix& b, int band, const double* w, double abandon_above, DtwScratch& s) {
  checkSizes(a, b);
  const int n = static_cast<int>(a.rows());
  const Eigen::Index dims = a.cols();
  band = std::clamp(band, 0, n - 1);
  s.previous.assign(static_cast<size_t>(n + 1), kInf);
  s.current.assign(static_cast<size_t>(n + 1), kInf);
  // Column index shifted by one: [0] is the boundary.
  s.previous[0] = 0;
  for (int i = 0; i < n; ++i) {
    const int lo = std::max(0, i - band), hi = std::min(n - 1, i + band);
    std::fill(s.current.begin(), s.current.end(), kInf);
    double row_min = kInf;
    const double* ai = a.row(i).data();
    for (int j = lo; j <= hi; ++j) {
      const double best = std::min({s.previous[static_cast<size_t>(j)], s.previous[static_cast<size_t>(j + 1)],
                                    s.current[static_cast<size_t>(j)]});
      const double v = best + frameCost(ai, b.row(j).data(), w, dims);
      s.current[static_cast<size_t>(j + 1)] = v;
      row_min = std::min(row_min, v);
    }
    if (row_min > abandon_above) return kInf;
    std::swap(s.previous, s.current);
    if (i == 0) s.previous[0] = kInf;  // the boundary (0, 0) start is used once
  }
  return s.previous[static_cast<size_t>(n)];
}

std::vector<std::pair<int, int>> dtwPath(const FrameMatrix& a, const FrameMatrix& b, int band, const double* w) {
  checkSizes(a, b);
  const int n = static_cast<int>(a.rows());
  band = std::clamp(band, 0, n - 1);
  std::vector<double> D(static_cast<size_t>(n * n), kInf);
  auto at = [&](int i, int j) -> double& { return D[static_cast<size_t>(i * n + j)]; };
  for (int i = 0; i < n; ++i)
    for (int j = std::max(0, i - band); j <= std::min(n - 1, i + band); ++j) {
      double best = 0;
      if (i > 0 || j > 0) {
        best = kInf;
        if (i > 0) best = std::min(best, at(i - 1, j));
        if (j > 0) best = std::min(best, at(i, j - 1));
        if (i > 0 && j > 0) best = std::min(best, at(i - 1, j - 1));
      }
      at(i, j) = best + frameCost(a.row(i).data(), b.row(j).data(), w, a.cols());
    }
  std::vector<std::pair<int, int>> path{{n - 1, n - 1}};
  int i = n - 1, j = n - 1;
  while (i > 0 || j > 0) {
    if (i == 0) --j;
    else if (j == 0) --i;
    else {
      const double diag = at(i - 1, j - 1), up = at(i - 1, j), left = at(i, j - 1);
      if (diag <= up && diag <= left) --i, --j;
      else if (up <= left) --i;
      else --j;
    }
    path.emplace_back(i, j);
  }
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace mmmsim::recognition

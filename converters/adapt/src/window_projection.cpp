#include "window_projection.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mmmsim::adapt::detail {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr int kPad = 2;  ///< e is stored with two zeros on each side (the fixed frames)
}  // namespace

void WindowProjection::buildRows(const JointRows& jr, int first, int last) {
  rows_.clear();
  const int n = jr.n;
  const double* q = jr.q;
  const auto local = [&](int frame) { return frame >= first && frame < last; };
  const auto add = [&](int frame, int width, const double* a, double bound_lo, double bound_hi, double row_scale) {
    Row r;
    r.frame = frame;
    r.offset = 0;
    r.crossing = false;
    for (int i = 0; i < 3; ++i) {
      const bool in = i < width && local(frame + i);
      r.c[i] = in ? a[i] * jr.scale / row_scale : 0.0;
      if (i < width) {
        r.offset += a[i] * q[frame + i] / row_scale;
        if (!in) r.crossing = true;
      }
    }
    r.lo = bound_lo / row_scale;
    r.hi = bound_hi / row_scale;
    rows_.push_back(r);
  };
  for (int k = first; k < last; ++k) {
    const double a[1] = {1.0};
    if (std::isfinite(jr.lo) || std::isfinite(jr.hi)) add(k, 1, a, jr.lo, jr.hi, jr.scale);
  }
  for (int k = std::max(0, first - 1); k < std::min(n - 1, last); ++k) {
    const double a[2] = {-1.0, 1.0};
    add(k, 2, a, -jr.step_bound[k], jr.step_bound[k], jr.step_bound[k]);
  }
  for (int k = std::max(0, first - 2); k < std::min(n - 2, last); ++k) {
    const double a[3] = {jr.alpha[k], -(jr.alpha[k] + jr.gamma[k]), jr.gamma[k]};
    add(k, 3, a, -jr.accel_bound[k], jr.accel_bound[k], jr.accel_bound[k]);
  }
}

void WindowProjection::newtonSolve(const std::vector<double>& rc_lo, const std::vector<double>& rc_hi) {
  // (I + Σ W c cᵀ) Δe = −r_d + Σ c·[(rc_lo/s_lo − W_lo r_lo) − (rc_hi/s_hi − W_hi r_hi)]
  const int rows = static_cast<int>(rows_.size());
  std::fill(rhs_.begin(), rhs_.end(), 0.0);
  // −r_d = −e + Σ (z_lo − z_hi) c, folded into the same row loop.
  for (int r = 0; r < rows; ++r) {
    const Row& row = rows_[r];
    const double g = (z_lo_[r] - z_hi_[r]) + (rc_lo[r] * inv_s_lo_[r] - w_lo_[r] * r_lo_[r]) -
                     (rc_hi[r] * inv_s_hi_[r] - w_hi_[r] * r_hi_[r]);
    const int i = row.frame - first_ + kPad;
    rhs_[i] += row.c[0] * g;
    rhs_[i + 1] += row.c[1] * g;
    rhs_[i + 2] += row.c[2] * g;
  }
  for (int k = 0; k < m_; ++k) de_[k] = rhs_[k + kPad] - e_[k + kPad];
  ldlt_.solve(de_);
  for (int k = 0; k < m_; ++k) rhs_[k + kPad] = de_[k];  // Δe padded (rhs_ reused), zeros outside
  for (int k = 0; k < kPad; ++k) rhs_[k] = rhs_[m_ + kPad + k] = 0.0;
  for (int r = 0; r < rows; ++r) {
    const Row& row = rows_[r];
    const int i = row.frame - first_ + kPad;
    const double dv = row.c[0] * rhs_[i] + row.c[1] * rhs_[i + 1] + row.c[2] * rhs_[i + 2];
    ds_lo_[r] = mask_lo_[r] * (dv + r_lo_[r]);  // a missing side keeps s = 1, z = 0
    dz_lo_[r] = rc_lo[r] * inv_s_lo_[r] - w_lo_[r] * ds_lo_[r];
    ds_hi_[r] = mask_hi_[r] * (-dv + r_hi_[r]);
    dz_hi_[r] = rc_hi[r] * inv_s_hi_[r] - w_hi_[r] * ds_hi_[r];
  }
}

WindowResult WindowProjection::solve(const JointRows& jr, int first, int last, double* y_out, int max_iterations,
                                     double tolerance) {
  WindowResult result;
  first_ = first;
  m_ = last - first;
  buildRows(jr, first, last);
  const int rows = static_cast<int>(rows_.size());
  for (std::vector<double>* v : {&s_lo_, &s_hi_, &z_lo_, &z_hi_, &r_lo_, &r_hi_, &w_lo_, &w_hi_, &ds_lo_,
                                 &ds_hi_, &dz_lo_, &dz_hi_, &rc_lo_, &rc_hi_, &inv_s_lo_, &inv_s_hi_, &inv_z_lo_, &inv_z_hi_, &mask_lo_, &mask_hi_})
    v->assign(rows, 0.0);
  e_.assign(m_ + 2 * kPad, 0.0);
  rhs_.assign(m_ + 2 * kPad, 0.0);
  de_.assign(m_, 0.0);
  // Start at e = 0 (y = q), slacks at least 1 (a bound's half-width), duals 1. An infinite bound
  // is an inequality that is never there: slack 1, dual 0, residual 0 throughout.
  std::vector<char> has_lo(rows), has_hi(rows);
  int inequalities = 0;
  // Slacks start at least at √(worst violation) (≥ 1): with a jump of many radians the rows are
  // violated by 1e5 of their bounds, and slacks of 1 there made the steps tiny (and tripped the
  // infeasibility test); the square root took fewer iterations than the violation itself.
  double worst_violation = 1;
  for (const Row& row : rows_)
    worst_violation = std::max({worst_violation, std::isfinite(row.lo) ? row.lo - row.offset : 0.0,
                                std::isfinite(row.hi) ? row.offset - row.hi : 0.0});
  worst_violation = std::sqrt(worst_violation);
  for (int r = 0; r < rows; ++r) {
    const Row& row = rows_[r];
    has_lo[r] = std::isfinite(row.lo);
    has_hi[r] = std::isfinite(row.hi);
    s_lo_[r] = has_lo[r] ? std::max(row.offset - row.lo, worst_violation) : 1.0;
    s_hi_[r] = has_hi[r] ? std::max(row.hi - row.offset, worst_violation) : 1.0;
    z_lo_[r] = has_lo[r] ? 1.0 : 0.0;
    z_hi_[r] = has_hi[r] ? 1.0 : 0.0;
    mask_lo_[r] = has_lo[r] ? 1.0 : 0.0;
    mask_hi_[r] = has_hi[r] ? 1.0 : 0.0;
    inequalities += has_lo[r] + has_hi[r];
  }
  double best_merit = std::numeric_limits<double>::infinity();
  double offset_size = 1;
  for (const Row& row : rows_) offset_size = std::max(offset_size, std::abs(row.offset));
  double primal_history[6] = {0, 0, 0, 0, 0, 0}, mu_start = 0;
  best_e_ = e_;
  for (int iteration = 0; iteration < max_iterations; ++iteration) {
    result.iterations = iteration + 1;
    // One pass over the rows: residuals, the weights W = z/s, the stationarity sum Σ (z_lo − z_hi) c
    // (into rhs_) and the Newton matrix I + Σ (W_lo + W_hi) c cᵀ (pentadiagonal, into d0_, d1_, d2_).
    double primal = 0, complementarity = 0;
    std::fill(rhs_.begin(), rhs_.end(), 0.0);
    d0_.assign(m_ + 2 * kPad, 1.0);
    d1_.assign(m_ + 2 * kPad, 0.0);
    d2_.assign(m_ + 2 * kPad, 0.0);
    for (int r = 0; r < rows; ++r) {
      const Row& row = rows_[r];
      const int i = row.frame - first_ + kPad;
      const double* c = row.c;
      const double value = row.offset + c[0] * e_[i] + c[1] * e_[i + 1] + c[2] * e_[i + 2];
      r_lo_[r] = has_lo[r] ? value - row.lo - s_lo_[r] : 0.0;
      r_hi_[r] = has_hi[r] ? row.hi - value - s_hi_[r] : 0.0;
      // The only divisions of an iteration: 1/s and 1/z (0 for a missing side, which never limits a step).
      inv_s_lo_[r] = 1.0 / s_lo_[r];
      inv_s_hi_[r] = 1.0 / s_hi_[r];
      inv_z_lo_[r] = has_lo[r] ? 1.0 / z_lo_[r] : 0.0;
      inv_z_hi_[r] = has_hi[r] ? 1.0 / z_hi_[r] : 0.0;
      w_lo_[r] = z_lo_[r] * inv_s_lo_[r];
      w_hi_[r] = z_hi_[r] * inv_s_hi_[r];
      primal = std::max(primal, std::max(std::abs(r_lo_[r]), std::abs(r_hi_[r])));
      complementarity += s_lo_[r] * z_lo_[r] + s_hi_[r] * z_hi_[r];
      const double g = z_lo_[r] - z_hi_[r];
      rhs_[i] += c[0] * g;
      rhs_[i + 1] += c[1] * g;
      rhs_[i + 2] += c[2] * g;
      const double w = w_lo_[r] + w_hi_[r];
      d0_[i] += w * c[0] * c[0];
      d0_[i + 1] += w * c[1] * c[1];
      d0_[i + 2] += w * c[2] * c[2];
      d1_[i] += w * c[0] * c[1];
      d1_[i + 1] += w * c[1] * c[2];
      d2_[i] += w * c[0] * c[2];
    }
    const double mu = inequalities > 0 ? complementarity / inequalities : 0.0;
    double dual = 0;
    for (int k = 0; k < m_; ++k) dual = std::max(dual, std::abs(e_[k + kPad] - rhs_[k + kPad]));
    // Keep the best iterate: near the end the Newton systems grow ill-conditioned (weights z/s
    // of 1e±20) and the stationarity residual can grow again once μ is tiny.
    // Relative to the problem's size (OSQP-style): rows' values and the variables can reach 1e5
    // (a jump of many radians), where 1e-6 absolute is below double precision.
    double e_size = 1;
    for (int k = 0; k < m_; ++k) e_size = std::max(e_size, std::abs(e_[k + kPad]));
    const double merit = std::max({primal / offset_size, dual / e_size, mu});
    if (merit < best_merit) {
      best_merit = merit;
      best_e_ = e_;
    }
    if (merit <= tolerance || mu < 1e-16) break;
    // Infeasible (the frames held outside leave the window too little room): the primal residual
    // stalls while the duals diverge. Give up early; the caller grows the window.
    primal_history[iteration % 6] = primal;
    if (iteration >= 6 && primal > 1e-3 && primal > 0.8 * primal_history[(iteration + 1) % 6] &&
        mu > 1e3 * mu_start) {
      result.infeasible = true;
      break;
    }
    if (iteration == 0) mu_start = mu;
    f0_.assign(d0_.begin() + kPad, d0_.begin() + kPad + m_);
    f1_.assign(d1_.begin() + kPad, d1_.begin() + kPad + m_);
    f2_.assign(d2_.begin() + kPad, d2_.begin() + kPad + m_);
    ldlt_.factor(f0_, f1_, f2_);
    // Predictor (affine scaling).
    for (int r = 0; r < rows; ++r) {
      rc_lo_[r] = -s_lo_[r] * z_lo_[r];
      rc_hi_[r] = -s_hi_[r] * z_hi_[r];
    }
    newtonSolve(rc_lo_, rc_hi_);
    const auto stepLength = [&] {  // the largest α ≤ 1 keeping s and z ≥ 0: 1 / max(1, −Δs/s, −Δz/z)
      double inverse = 1.0;
      for (int r = 0; r < rows; ++r) {
        inverse = std::max(inverse, std::max(-ds_lo_[r] * inv_s_lo_[r], -dz_lo_[r] * inv_z_lo_[r]));
        inverse = std::max(inverse, std::max(-ds_hi_[r] * inv_s_hi_[r], -dz_hi_[r] * inv_z_hi_[r]));
      }
      return 1.0 / inverse;
    };
    const double alpha_aff = stepLength();
    double mu_aff = 0;
    for (int r = 0; r < rows; ++r)
      mu_aff += (s_lo_[r] + alpha_aff * ds_lo_[r]) * (z_lo_[r] + alpha_aff * dz_lo_[r]) +
                (s_hi_[r] + alpha_aff * ds_hi_[r]) * (z_hi_[r] + alpha_aff * dz_hi_[r]);
    mu_aff = inequalities > 0 ? mu_aff / inequalities : 0.0;
    const double sigma = mu > 0 ? std::pow(mu_aff / mu, 3) : 0.0;
    // Corrector: centring plus the second-order term of the predictor.
    for (int r = 0; r < rows; ++r) {
      rc_lo_[r] = mask_lo_[r] * (-s_lo_[r] * z_lo_[r] + sigma * mu - ds_lo_[r] * dz_lo_[r]);
      rc_hi_[r] = mask_hi_[r] * (-s_hi_[r] * z_hi_[r] + sigma * mu - ds_hi_[r] * dz_hi_[r]);
    }
    newtonSolve(rc_lo_, rc_hi_);
    const double alpha = std::min(1.0, 0.995 * stepLength());
    for (int k = 0; k < m_; ++k) e_[k + kPad] += alpha * rhs_[k + kPad];
    for (int r = 0; r < rows; ++r) {
      s_lo_[r] += alpha * ds_lo_[r];
      z_lo_[r] += alpha * dz_lo_[r];
      s_hi_[r] += alpha * ds_hi_[r];
      z_hi_[r] += alpha * dz_hi_[r];
    }
  }
  result.converged = best_merit <= tolerance;
  for (int k = 0; k < m_; ++k) y_out[first + k] = jr.q[first + k] + jr.scale * best_e_[k + kPad];
  // A row across the border at its bound: the optimum would move frames outside too.
  for (int r = 0; r < rows; ++r) {
    const Row& row = rows_[r];
    if (!row.crossing) continue;
    const int i = row.frame - first_ + kPad;
    const double value = row.offset + row.c[0] * best_e_[i] + row.c[1] * best_e_[i + 1] + row.c[2] * best_e_[i + 2];
    const bool active = (has_lo[r] && value - row.lo < 1e-5) || (has_hi[r] && row.hi - value < 1e-5);
    if (active) (row.frame < first ? result.left_active : result.right_active) = true;
  }
  return result;
}

}  // namespace mmmsim::adapt::detail

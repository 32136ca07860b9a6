#pragma once
// The corrected centre-of-mass path (floor plane, metres): the smallest smooth shift Δ of a
// retargeted motion's CoM such that, on every frame with support,
//   static: the CoM's projection lies at least `static_margin_m` inside the support polygon, and
//   dynamic: the cart-table ZMP  p = c − (h / g) · c̈  (Kajita et al. 2003) lies `zmp_margin_m` inside,
// solved over the whole motion at once — the batch form of preview control (every future
// support polygon is known) — as a sparse least-squares problem in Δ:
//   Σ_k ‖Δ_k‖²  +  w_acc Σ_k ‖c̈_k‖²                   stay close to the first path; move smoothly
//   + w_static Σ (n·c_k − b + m_static)²₊             per polygon edge (one-sided)
//   + w_zmp    Σ (n·p_k − b + m_zmp)²₊                 per polygon edge (one-sided)
// with the one-sided terms by an active set (the violated edges of the last iterate).
// Static has 10⁴ × the ZMP's weight: a slowed-down motion (the timing stage) needs the static
// criterion; where both hold, every uniformly slower copy holds too (its ZMP is a convex
// combination of c and p).
#include <Eigen/Core>
#include <vector>

#include "support_polygon.hpp"

namespace mmmsim::converters::robot_retarget_detail {

struct ComPathInput {
  std::vector<double> t_s;                  ///< per frame
  std::vector<Eigen::Vector2d> com_xy_m;    ///< the uncorrected CoM, floor plane
  std::vector<double> com_height_m;         ///< above the floor
  std::vector<SupportPolygon> support;      ///< per frame; empty: no constraint
};

struct ComPathSettings {
  double static_margin_m = 0.02;
  double zmp_margin_m = 0.01;
  double acc_weight_s4 = 1e-4;   ///< w_acc: 1 m/s² of CoM acceleration costs as much as 1 cm of shift
  double zmp_weight = 1e2;       ///< 1 cm of ZMP outside costs as much as 10 cm of shift
  double static_weight = 1e6;
  int max_rounds = 20;           ///< active-set rounds
};

/// Per frame Δ (m) to add to the CoM. Frames without support get the smooth continuation.
std::vector<Eigen::Vector2d> planComShift(const ComPathInput& in, const ComPathSettings& settings);

/// The cart-table ZMP of a CoM path (central second differences; the ends use their neighbour's
/// acceleration).
std::vector<Eigen::Vector2d> cartTableZmp(const std::vector<double>& t_s, const std::vector<Eigen::Vector2d>& com_xy_m,
                                          const std::vector<double>& com_height_m);

}  // namespace mmmsim::converters::robot_retarget_detail

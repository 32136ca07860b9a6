#pragma once
// One frame's bounded weighted least-squares problem on a private copy of the compiled MMM
// model: residuals √w·(p_world_site − p_world_marker) [m] for the visible markers plus a prior
// √λ·(q − q_prior); Jacobians from mj_jacSite after mj_kinematics + mj_comPos. Solved by Ceres
// (Levenberg–Marquardt, dense QR) with the MMM joint limits as parameter bounds. The problem
// object is built once and re-solved per frame (no per-frame allocation in the cost function).
#include <Eigen/Core>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "mmmsim/sim/model.hpp"

namespace mmmsim::markerfit::detail {

class FrameSolver {
 public:
  /// `site_ids` / `weights`: one per fitted marker. prior_weight in m/rad (see FitOptions).
  FrameSolver(const sim::Model& model, std::vector<int> site_ids, std::vector<double> weights, double prior_weight);
  ~FrameSolver();
  FrameSolver(const FrameSolver&) = delete;
  FrameSolver& operator=(const FrameSolver&) = delete;

  int nq() const { return nq_; }
  int markerCount() const { return static_cast<int>(site_ids_.size()); }

  struct Result {
    int iterations = 0;
    bool converged = false;
  };
  /// Fits q (qpos, m and rad; in: start, out: solution) to the targets (marker i at
  /// targets_m.col(i), used when visible[i]). The prior pulls towards q_prior.
  Result solve(const Eigen::Matrix3Xd& targets_m, const std::vector<char>& visible, const Eigen::VectorXd& q_prior,
               Eigen::VectorXd& q, int max_iterations);

  /// Forward kinematics at q; afterwards sitePosition / siteRotation refer to q.
  void kinematics(const Eigen::VectorXd& q);
  Eigen::Vector3d sitePosition(int marker) const;
  /// World rotation of the body that carries the marker's site.
  Eigen::Matrix3d siteBodyRotation(int marker) const;
  /// Moves marker i's site by delta in its body's frame [m].
  void moveSite(int marker, const Eigen::Vector3d& delta_body_m);
  Eigen::Vector3d siteLocalPosition(int marker) const;

  /// Clamps q into the joint bounds.
  void clampToBounds(Eigen::VectorXd& q) const;
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

 private:
  class Cost;
  struct Impl;
  mjModel* model_ = nullptr;  // private copy: calibration moves its sites
  mjData* data_ = nullptr;
  int nq_ = 0;
  std::vector<int> site_ids_;
  Eigen::VectorXd lower_, upper_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace mmmsim::markerfit::detail

#pragma once
// One frame's bounded weighted least-squares problem (frame_problem.hpp) on a private copy of the
// compiled MMM model, solved by the hand-written bounded LM (lm_solver.hpp) or by Ceres
// (ceres_solver.hpp). Also gives the kinematics the driver needs (site positions, body
// rotations) and moves sites for the per-capture calibration.
#include <Eigen/Core>
#include <memory>
#include <vector>

#include <mujoco/mujoco.h>

#include "frame_problem.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::markerfit::detail {

class CeresSolver;
class LmSolver;

class FrameSolver {
 public:
  /// `site_ids` / `weights`: one per fitted marker. prior_weight λ in m/rad (see FitOptions).
  FrameSolver(const sim::Model& model, std::vector<int> site_ids, const std::vector<double>& weights, double prior_weight,
              Solver kind);
  ~FrameSolver();
  FrameSolver(const FrameSolver&) = delete;
  FrameSolver& operator=(const FrameSolver&) = delete;

  int nq() const { return nq_; }
  int markerCount() const { return static_cast<int>(problem_.site_ids.size()); }

  using Result = SolveResult;
  /// Fits q (qpos, m and rad; in: start, out: solution) to the targets (marker i at
  /// targets_m.col(i), used when visible[i]). The prior pulls towards q_prior.
  Result solve(const Eigen::Matrix3Xd& targets_m, const std::vector<char>& visible, const Eigen::VectorXd& q_prior,
               Eigen::VectorXd& q, int max_iterations);

  /// Forward kinematics at q; afterwards sitePosition / siteBodyRotation refer to q.
  void kinematics(const Eigen::VectorXd& q);
  Eigen::Vector3d sitePosition(int marker) const;
  /// World rotation of the body that carries the marker's site.
  Eigen::Matrix3d siteBodyRotation(int marker) const;
  /// Id of the body that carries marker i's site.
  int siteBodyId(int marker) const;
  /// Moves marker i's site by delta in its body's frame [m].
  void moveSite(int marker, const Eigen::Vector3d& delta_body_m);
  Eigen::Vector3d siteLocalPosition(int marker) const;

  /// Clamps q into the joint bounds.
  void clampToBounds(Eigen::VectorXd& q) const;
  const Eigen::VectorXd& lower() const { return problem_.lower; }
  const Eigen::VectorXd& upper() const { return problem_.upper; }

 private:
  sim::ModelCopy copy_;  // the solver's private model (calibration moves its sites) and state
  FrameProblem problem_;
  int nq_ = 0;
  Solver kind_;
  std::unique_ptr<LmSolver> lm_;
  std::unique_ptr<CeresSolver> ceres_;
};

}  // namespace mmmsim::markerfit::detail

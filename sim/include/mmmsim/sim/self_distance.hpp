#pragma once
// The self-distance term both retargetings use as a constraint (adapt's constrained retargeting
// of ARMAR-III, the generic retargeting of converters/robot_retarget): on a model copy tuned with
// tuneForContactQueries, the self-contacts closer than a target distance, and the gradient of a
// contact's distance in the solver's variables. One implementation, so that both see the same
// pairs, distances and derivatives as the checker's collision probe.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <vector>

namespace mmmsim::sim {

/// Indices into d.contact (after mj_collision) of the self-contacts with dist < target_m.
void selfContactsCloserThan(const mjModel& m, const mjData& d, double target_m, std::vector<int>& active);

/// The smallest distance of a self-contact in d.contact (+∞ when none is within the margins).
double smallestSelfDistance(const mjModel& m, const mjData& d);

/// d(dist)/dq of one contact in the columns `dof_adr`: nᵀ(J(b2, p2) − J(b1, p1)), with p1, p2 the
/// witness points on geom1 and geom2 and n the contact normal (from geom1 towards geom2). Needs
/// mj_kinematics and mj_comPos on d. Holds the 3 × nv scratch Jacobians.
class SelfDistanceGradient {
 public:
  explicit SelfDistanceGradient(const mjModel& m);
  void compute(const mjModel& m, const mjData& d, const mjContact& contact, const std::vector<int>& dof_adr, Eigen::VectorXd& gradient);

 private:
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jac1_, jac2_;
};

}  // namespace mmmsim::sim

#pragma once
// One frame's least-squares problem in the robot's layout joints (MuJoCo units): the residuals of
// robot_retarget.hpp, evaluated with mj_kinematics and mj_jac* on one sim::Data.
#include <Eigen/Core>
#include <optional>
#include <vector>

#include "mmmsim/converters/solve/bounded_lm.hpp"
#include "mmmsim/sim/self_distance.hpp"
#include "retarget_setup.hpp"

namespace mmmsim::converters::robot_retarget_detail {

/// The targets of one frame, in the robot's world (metres).
struct FrameTargets {
  std::vector<Eigen::Matrix3d> R_rw_segment;   ///< per segment
  std::vector<Eigen::Vector3d> v_rw_landmark;  ///< per landmark: root → landmark
  Eigen::Vector3d p_rw_pelvis = Eigen::Vector3d::Zero();
  bool has_com = false;                                ///< the balance correction's CoM goal is set
  Eigen::Vector2d com_xy_m = Eigen::Vector2d::Zero();  ///< the whole robot's CoM, floor plane
};

class FrameProblem final : public solve::LeastSquaresProblem<Eigen::Dynamic> {
 public:
  FrameProblem(const Setup& setup, const RobotRetargetOptions& options);
  /// The same problem whose solves stop at `settings` (e.g. a pass that only finds the stance pins).
  FrameProblem(const Setup& setup, const RobotRetargetOptions& options, const solve::LmSettings& settings);

  /// Solves for x (in: start, out: solution; MuJoCo units per layout column). `pins`: per foot,
  /// the site's target (stance pin or swing point) or nullopt; `lift_m`: per foot, how far above the
  /// floor its sole spheres must stay (swing clearance), or empty for 0; `pin_weight`: per foot,
  /// the target's weight per m² (empty: w_c).
  /// With options.self_collision, the self-distance penalty
  /// is solved in shifted-penalty rounds until every checked pair is clearance + buffer apart (or
  /// the rounds run out; the result's iterations are those of all rounds).
  solve::LmResult solve(const FrameTargets& targets, const std::vector<std::optional<Eigen::Vector3d>>& pins,
                        const Eigen::VectorXd& x_previous, Eigen::VectorXd& x, int max_iterations,
                        const std::vector<double>& lift_m = {}, const std::vector<double>& pin_weight = {});

  double cost(const Eigen::VectorXd& x) override;
  void normalEquations(const Eigen::VectorXd& x, Eigen::MatrixXd& H, Eigen::VectorXd& g) override;

  /// Kinematics at x (for reading positions after a solve).
  void pose(const Eigen::VectorXd& x);
  const mjData& data() const { return *copy_.data(); }

  /// The smallest self-distance at x [m] (+∞ when no checked pair is within the horizon).
  double minSelfDistance(const Eigen::VectorXd& x);
  /// The continuity weight of the following solves (default: the options' w_prev).
  void setContinuityWeight(double w) { previous_weight_ = w; continuity_per_column_.resize(0); }
  /// Per layout column weights instead (settling: the base heavier than the joints).
  void setContinuityWeights(const Eigen::VectorXd& w) { continuity_per_column_ = w; }

 private:
  using Jac = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;
  /// J (3 × variables) from a MuJoCo 3 × nv Jacobian.
  void columns(const Jac& jac, Eigen::Matrix<double, 3, Eigen::Dynamic>& J) const;
  void accumulate(const Eigen::Matrix<double, 3, Eigen::Dynamic>& J, const Eigen::Vector3d& r, Eigen::MatrixXd& H, Eigen::VectorXd& g) const;

  const Setup& setup_;
  RobotRetargetOptions options_;
  sim::ModelCopy copy_;  ///< the robot, tuned for self-distance queries (kinematics unchanged)
  solve::BoundedLm<Eigen::Dynamic> lm_;
  const FrameTargets* targets_ = nullptr;
  const std::vector<std::optional<Eigen::Vector3d>>* pins_ = nullptr;
  Eigen::VectorXd x_previous_;
  double previous_weight_;
  Eigen::VectorXd continuity_per_column_;  ///< empty: previous_weight_ for every column
  std::vector<Eigen::Vector3d> r_segment_, r_landmark_, r_pin_;
  std::vector<double> r_sole_;  ///< per sole sphere; 0 when above the floor
  std::vector<int> sole_foot_;  ///< per sole sphere: its foot in setup.feet, −1 when none
  std::vector<double> lift_m_;  ///< per foot, this solve's clearance
  std::vector<double> pin_sqrt_w_;  ///< per foot, √ of this solve's target weight
  Eigen::Vector3d r_pelvis_ = Eigen::Vector3d::Zero();
  double target_distance_m_ = 0;   ///< self-distance penalty: pairs closer than this pay
  double carried_shift_m_ = 0;     ///< the last frame's penalty shift (consecutive frames need about the same)
  bool solved_once_ = false;       ///< the first solve starts without the self-distance term
  std::vector<int> active_;        ///< contacts of the last cost() closer than the target distance
  sim::SelfDistanceGradient distance_gradient_;
  Eigen::VectorXd Jd_;
  Eigen::Vector3d r_com_ = Eigen::Vector3d::Zero();  ///< z unused
  int root_body_ = 0;
  double total_mass_ = 1;
  std::vector<char> carries_;   ///< per layout column: in the CoM residual.s Jacobian (base_x, base_y)

  Jac jacp_, jacr_, jacp_root_;
  Eigen::Matrix<double, 3, Eigen::Dynamic> J_;
};

}  // namespace mmmsim::converters::robot_retarget_detail

#pragma once
// A trajectory as the checks see it: the motion's values bound to the joints of a compiled MuJoCo
// model, in MuJoCo units (radians for hinges, metres for slides), one row per frame.
#include <mujoco/mujoco.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::validate {

/// One entry of the motion's layout and the MuJoCo joint that carries it.
struct JointBinding {
  std::string name;        ///< MJCF joint name (= the layout's component name)
  int joint_id = -1;       ///< MuJoCo joint id
  int qpos_adr = -1;       ///< its address in qpos
  bool translation = false;  ///< slide joint: metres in MuJoCo, millimetres in files and reports

  /// Converts a MuJoCo-unit value (rad, m, rad/s, m/s, …) to file/report units (rad, mm, …).
  double toFileUnits(double model_value) const { return translation ? model_value * 1000.0 : model_value; }
};

/// Rows are frames, columns the bound joints; row-major so that one frame is contiguous.
using StateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Trajectory {
  std::vector<JointBinding> joints;   ///< one per column of `q`, in the motion's layout order
  std::vector<double> timestamps_ms;  ///< one per frame, as given (not checked here)
  StateMatrix q;                      ///< frames × joints, MuJoCo units (rad, m); may hold NaN

  int frameCount() const { return static_cast<int>(q.rows()); }
  int jointCount() const { return static_cast<int>(q.cols()); }
};

/// Binds every component of `motion.layout` to the hinge or slide joint of the same name in
/// `model` (through sim::QposMap) and converts the frames (mm → m for translations). Values are
/// copied as they are, NaN included: finding them is the job of NonFiniteCheck. Throws
/// InputError naming the joint when the model has no such joint or it is not a hinge or slide
/// of the layout's kind, or when timestamps and frames disagree in number.
Trajectory bindTrajectory(const sim::Model& model, const Motion& motion);

/// Joints of a model in qpos order as a hinge layout (hinges as rotations, slides as
/// translations), for models given only as MJCF. Throws InputError when the model has a free or
/// ball joint (those do not fit a layout of scalar joints) or an unnamed joint.
LayoutPtr layoutOfModel(const mjModel& model, const std::string& layout_name);

}  // namespace mmmsim::validate

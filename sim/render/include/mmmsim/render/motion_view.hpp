#pragma once
// What `mmmsim view` shows: an MMM motion on the MMM model and, side by side, the same motion
// converted to a robot (ARMAR-III through f2), frame by frame, with the geoms in contact
// (penetrating, among the pairs the allowed-collision list checks) highlighted in red.
// The two models stay separate (own mjModel/mjData, own collisions); their geoms are drawn into
// one mjvScene (mjv_updateScene + mjv_addGeoms), the robot shifted sideways for display only.
// Used by the interactive window and by the headless video recorder (viewer.hpp).
#include <mujoco/mujoco.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "mmmsim/core/motion.hpp"
#include "mmmsim/models/model_description.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/sim/qpos_map.hpp"

namespace mmmsim::render {

struct MotionViewOptions {
  /// How far the robot is drawn from its true place, towards the MMM's right at the first frame
  /// (metres): f2 puts the platform under the human's root, so both would overlap.
  double robot_offset_m = 1.3;
  bool highlight_collisions = true;
  /// Penetration depth (m) above which a contact counts as a collision (0: any touching).
  double collision_depth_m = 0.0;
};

/// A robot given as a compiled model (e.g. the user's MJCF of a robot definition) with its motion
/// in that model's layout, and how its world turns into the MMM's for display (G1: x forward, y
/// left; the MMM: x right, y forward).
struct ViewRobot {
  sim::Model model;
  Motion motion;
  Eigen::Matrix3d R_mmm_robot = Eigen::Matrix3d::Identity();
};

class MotionView {
 public:
  /// `mmm_model` must contain the MMM layout's joints; `robot` (optional) is the robot's model and
  /// its motion in that model's layout (same number of frames as `mmm`).
  MotionView(const models::ModelDescription& mmm_model, Motion mmm,
             std::optional<std::pair<models::ModelDescription, Motion>> robot, const MotionViewOptions& options = {});
  /// The same with the robot as a compiled model, drawn turned by robot.R_mmm_robot.
  MotionView(const models::ModelDescription& mmm_model, Motion mmm, std::optional<ViewRobot> robot, const MotionViewOptions& options = {});

  int frameCount() const { return mmm_.frameCount(); }
  int frame() const { return frame_; }
  double timeMs(int f) const { return mmm_.timestamps_ms.at(static_cast<size_t>(f)); }
  bool hasRobot() const { return robot_ != nullptr; }
  void setHighlight(bool on) { options_.highlight_collisions = on; }
  bool highlight() const { return options_.highlight_collisions; }

  /// Poses both models at frame f (clamped to the motion) and finds their contacts.
  void setFrame(int f);
  /// Fills `scene` with both models in the current frame, highlighted contacts, robot shifted.
  void fillScene(const mjvOption& option, mjvCamera& camera, mjvScene& scene);
  /// A free camera that frames both models at the current frame.
  void frameCamera(mjvCamera& camera) const;
  /// The model whose assets the mjrContext is made from (the MMM display model).
  const mjModel* primaryModel() const { return human_.model.get(); }
  /// "frame 12/300  t 0.400 s" and the colliding pairs ("MMM: LW–BT; ARMAR-III: none").
  std::string statusLine() const;
  std::string collisionText() const;
  int collisionCount() const { return static_cast<int>(human_.pairs.size() + (robot_ ? robot_->pairs.size() : 0)); }

 private:
  struct Part {
    sim::Model model;
    sim::Data data;
    std::unique_ptr<sim::QposMap> map;
    Motion motion;
    std::vector<char> geom_hit;                           // per geom: in a collision this frame
    std::vector<std::pair<std::string, std::string>> pairs;  // colliding body pairs (names)
    Part(sim::Model m, Motion motion_);
    void pose(int f, double collision_depth_m);
  };
  MotionViewOptions options_;
  Motion mmm_;
  Part human_;
  std::unique_ptr<Part> robot_;
  int frame_ = -1;
  Eigen::Vector2d heading_{0, 1};  // the MMM's facing direction at frame 0 (world xy, unit)
  Eigen::Vector3d robot_shift_m_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d R_mmm_robot_ = Eigen::Matrix3d::Identity();  // display only
};

}  // namespace mmmsim::render

#pragma once
// What the per-frame problem needs, measured once from both models: the robot's variables and
// bounds, the segment alignment, the landmarks with their limb ratios, the standing heights and the
// feet. Reasoning for the alignment and the scaling: ../README.md.
#include <Eigen/Core>
#include <string>
#include <vector>

#include "mmm_poser.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/sim/qpos_map.hpp"

namespace mmmsim::converters::robot_retarget_detail {

/// A point fixed in a robot body: a site, or the body origin (site = −1).
struct RobotPoint {
  int body = -1, site = -1;
};

/// A landmark L: its position relative to a root point of the same model (the torso for hands and
/// the head, the pelvis for feet), scaled by the limb ratio ℓ_robot / ℓ_human, plus the zero-pose
/// difference of the two models carried in the landmark's own segment frame.
struct Landmark {
  std::string name;              ///< the segment key, e.g. "hand_left"
  int segment = -1;              ///< index into Setup::segments (frame of d_seg_m)
  RobotPoint robot, robot_root;
  MmmPoint mmm, mmm_root;
  double ratio = 1;              ///< robot/human root→landmark distance in the zero pose
  double length_m = 1;           ///< robot root→landmark distance (normalises the residual)
  Eigen::Vector3d d_seg_m = Eigen::Vector3d::Zero();  ///< zero-pose correction, MMM segment frame
};

struct Foot {
  std::string name;
  RobotPoint robot;              ///< the definition's foot site
  MmmPoint mmm_ankle;            ///< stance detection
  MmmPoint mmm_sole;             ///< the MMM floor estimate (the lowest sole point of the motion)
  double site_height_m = 0;      ///< the site above the floor in the robot's standing zero pose
  double mmm_standing_ankle_m = 0;
  int landmark = -1;             ///< the foot's landmark (its unpinned target), −1 when none
  std::vector<int> geoms;        ///< the definition's sole geoms: the footprint of the support polygon
};

/// A sphere of a foot geom that touches the floor (a sphere, one end of a capsule, a box corner
/// with radius 0): its lowest point must stay on or above the floor.
struct SoleSphere {
  int geom = -1, body = -1;
  Eigen::Vector3d offset_geom_m = Eigen::Vector3d::Zero();  ///< centre in the geom frame
  double radius_m = 0;
};

struct Setup {
  const sim::Model* model = nullptr;
  LayoutPtr layout;
  std::vector<int> qpos_adr, dof_adr;  ///< per layout column
  std::vector<double> scale;           ///< per layout column: file unit → MuJoCo
  Eigen::VectorXd lower, upper;        ///< per column, MuJoCo units
  Eigen::Matrix3d R_robot_mmm = Eigen::Matrix3d::Identity();  ///< MMM world → robot world
  std::vector<AlignedSegment> segments;
  std::vector<MmmPoint> segment_mmm;   ///< per segment: the MMM body
  std::vector<Landmark> landmarks;
  int pelvis_body = -1;                ///< robot body of the "pelvis" segment (base position residual)
  int pelvis_segment = -1;             ///< its index in segments
  /// The pelvis body's position in the reference pose (robot world, m): without a floating base
  /// the MMM's world origin maps to it (no floor, no standing height: ARMAR-III, the MMM as a robot).
  Eigen::Vector3d p_rw_pelvis_ref = Eigen::Vector3d::Zero();
  /// Per robot world axis 1 where the layout's joints move the pelvis body, else 0 (ARMAR-III's
  /// platform: x, y; a fixed base: none): the pelvis residual leaves out what no joint can change.
  Eigen::Vector3d pelvis_axes = Eigen::Vector3d::Ones();
  MmmPoint mmm_root;
  double leg_ratio = 1, leg_length_m = 1;
  double robot_standing_base_z_m = 0;  ///< base_z with the soles on the floor in the zero pose
  double floor_z_m = 0;
  int base_x = -1, base_y = -1, base_z = -1;  ///< layout columns, −1 without a floating base
  std::vector<Foot> feet;
  std::vector<SoleSphere> soles;       ///< the spheres of every foot geom the floor pairs touch (floor residuals)
  Eigen::VectorXd zero_row_qpos;       ///< per column, MuJoCo units: the robot's standing reference pose
};

/// Throws InputError naming the definition for names the model lacks.
/// `reference_row`: the robot layout row (file units) the MMM zero pose maps to; empty: every joint 0.
Setup buildSetup(const sim::Model& robot, const LayoutPtr& layout, const models::RobotDefinition& definition, MmmPoser& mmm,
                 const Eigen::VectorXd& reference_row, double limit_margin);

/// A foot segment's orientation `R_rw_body` standing flat: its heading kept, its sole level as in
/// the reference pose (the robot body's orientation R_robot_mmm · C turned about the vertical).
Eigen::Matrix3d flatOnFloor(const Setup& setup, int segment, const Eigen::Matrix3d& R_rw_body);

/// The centre of a sole sphere after mj_kinematics.
Eigen::Vector3d soleCentre(const mjData& d, const SoleSphere& s);

/// World position of a robot point after mj_kinematics.
Eigen::Vector3d robotPoint(const mjData& d, const RobotPoint& p);

}  // namespace mmmsim::converters::robot_retarget_detail

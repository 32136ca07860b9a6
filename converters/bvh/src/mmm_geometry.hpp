#pragma once
// The MMM side of BVH conversion, read off models::buildMmm: per MMM joint its body, its MMM
// parent, where it sits and which way its segment points in the zero pose, and the map from the
// 52-vector to the description's qpos. Internal to mmmsim_bvh.
#include <Eigen/Core>
#include <array>
#include <string>
#include <vector>

#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/model_description.hpp"

namespace mmmsim::converters::detail {

struct MmmSegment {
  int layout_joint = -1;  ///< index in mmmLayout()->joints()
  std::string name;       ///< layout name: "RT", "P", "LS", …
  int body = -1;          ///< description body that carries the joint
  int parent = -1;        ///< index in MmmGeometry::segments of the MMM parent joint; −1 for RT
  Eigen::Vector3d p_zero_m = Eigen::Vector3d::Zero();  ///< joint centre in the zero pose, root at the origin [m]
  Eigen::Vector3d direction = Eigen::Vector3d::UnitZ();  ///< unit: where the segment points in the zero pose
  std::array<bool, 3> free{true, true, true};           ///< free X'Z'Y' angles
  int offset = 0;                                        ///< first index in the 52-vector
};

struct MmmGeometry {
  models::ModelDescription description;
  std::vector<MmmSegment> segments;    ///< rotational MMM joints, every parent before its children
  std::vector<int> qpos_of_component;  ///< 52-vector index → description qpos index
  /// Index in `segments` of the layout joint with this name, or −1.
  int segment(const std::string& name) const;
};

MmmGeometry mmmGeometry(double height_m, double mass_kg = 70.0);

/// qpos (m, rad) of one MMM frame (mm, rad).
Eigen::VectorXd qposOf(const MmmGeometry& geometry, const double* mmm_row);

}  // namespace mmmsim::converters::detail

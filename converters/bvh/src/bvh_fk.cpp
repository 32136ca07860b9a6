#include "mmmsim/converters/bvh_fk.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::converters {

Eigen::Matrix3d bvhLocalRotation(const BvhJoint& joint, const double* row) {
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  for (size_t k = 0; k < joint.channels.size(); ++k) {
    const BvhChannel c = joint.channels[k];
    if (isRotation(c)) R = R * axisRotation(channelAxis(c), row[joint.first_channel + static_cast<int>(k)] * (M_PI / 180.0));
  }
  return R;
}

void bvhForwardKinematics(const BvhSkeleton& skeleton, const double* row, BvhPose& pose) {
  const int n = skeleton.jointCount();
  const int sites = skeleton.endSiteCount();
  if (static_cast<int>(pose.R_world_joint.size()) != n) {
    pose.R_world_joint.resize(n);
    pose.p_world_joint.resize(n);
  }
  if (static_cast<int>(pose.p_world_end_site.size()) != sites) pose.p_world_end_site.resize(sites);
  int site = 0;
  for (int j = 0; j < n; ++j) {
    const BvhJoint& joint = skeleton.joints[j];
    Eigen::Vector3d t_parent_joint = joint.offset;
    Eigen::Matrix3d R_parent_joint = Eigen::Matrix3d::Identity();
    if (row) {
      bool has_position = false;
      Eigen::Vector3d position = Eigen::Vector3d::Zero();
      for (size_t k = 0; k < joint.channels.size(); ++k)
        if (!isRotation(joint.channels[k])) {
          has_position = true;
          position[static_cast<int>(channelAxis(joint.channels[k]))] = row[joint.first_channel + static_cast<int>(k)];
        }
      if (has_position) t_parent_joint = position;
      R_parent_joint = bvhLocalRotation(joint, row);
    }
    if (joint.parent < 0) {
      pose.R_world_joint[j] = R_parent_joint;
      pose.p_world_joint[j] = t_parent_joint;
    } else {
      const Eigen::Matrix3d& R_world_parent = pose.R_world_joint[joint.parent];
      pose.R_world_joint[j] = R_world_parent * R_parent_joint;
      pose.p_world_joint[j] = pose.p_world_joint[joint.parent] + R_world_parent * t_parent_joint;
    }
    for (const Eigen::Vector3d& offset : joint.end_sites)
      pose.p_world_end_site[site++] = pose.p_world_joint[j] + pose.R_world_joint[j] * offset;
  }
}

int bvhEndSiteIndex(const BvhSkeleton& skeleton, int joint) {
  int site = 0;
  for (int j = 0; j < joint; ++j) site += static_cast<int>(skeleton.joints[j].end_sites.size());
  return skeleton.joints[joint].end_sites.empty() ? -1 : site;
}

double bvhRestExtent(const BvhSkeleton& skeleton, Axis up) {
  BvhPose pose;
  bvhForwardKinematics(skeleton, nullptr, pose);
  const int a = static_cast<int>(up);
  double lo = INFINITY, hi = -INFINITY;
  for (const auto* points : {&pose.p_world_joint, &pose.p_world_end_site})
    for (const Eigen::Vector3d& p : *points) {
      lo = std::min(lo, p[a]);
      hi = std::max(hi, p[a]);
    }
  return std::isfinite(lo) ? hi - lo : 0.0;
}

BvhUnit bvhGuessUnit(const BvhSkeleton& skeleton, Axis up) {
  const double extent = bvhRestExtent(skeleton, up);
  for (BvhUnit unit : {BvhUnit::Metre, BvhUnit::Centimetre, BvhUnit::Millimetre, BvhUnit::Inch}) {
    const double height_m = extent * bvhUnitToMm(unit) / 1000.0;
    if (height_m >= 1.2 && height_m <= 2.3) return unit;
  }
  return BvhUnit::Unknown;
}

}  // namespace mmmsim::converters

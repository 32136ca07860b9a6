#include "mmmsim/validate/ground_track.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <stdexcept>

#include "mmmsim/sim/model.hpp"

namespace mmmsim::validate {
namespace {

using Eigen::Map;
using Eigen::Matrix3d;
using Eigen::Vector3d;
using RowMat = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

}  // namespace

double lowestPointAboveFloor_m(const mjModel& m, const mjData& d, int g, int floor) {
  const Vector3d n = Map<const RowMat>(d.geom_xmat + 9 * floor).col(2);  // the floor's normal (its z axis)
  const Vector3d p_world_floor = Map<const Vector3d>(d.geom_xpos + 3 * floor);
  const Vector3d p_world_geom = Map<const Vector3d>(d.geom_xpos + 3 * g);
  const Matrix3d R_world_geom = Map<const RowMat>(d.geom_xmat + 9 * g);
  const Vector3d a = R_world_geom.transpose() * n;  // the normal in the geom's frame
  const double* s = m.geom_size + 3 * g;
  const double centre = (p_world_geom - p_world_floor).dot(n);
  switch (m.geom_type[g]) {
    case mjGEOM_SPHERE: return centre - s[0];
    case mjGEOM_CAPSULE: return centre - std::abs(a.z()) * s[1] - s[0];  // radius, half-length along z
    case mjGEOM_CYLINDER: return centre - std::abs(a.z()) * s[1] - s[0] * std::sqrt(std::max(0.0, 1 - a.z() * a.z()));
    case mjGEOM_BOX: return centre - (a.cwiseAbs().array() * Map<const Vector3d>(s).array()).sum();
    case mjGEOM_ELLIPSOID: return centre - (a.array() * Map<const Vector3d>(s).array()).matrix().norm();
    case mjGEOM_MESH: {
      const int mesh = m.geom_dataid[g];
      const float* v = m.mesh_vert + 3 * m.mesh_vertadr[mesh];  // in the geom's frame
      double lowest = INFINITY;
      for (int i = 0; i < m.mesh_vertnum[mesh]; ++i)
        lowest = std::min(lowest, Vector3d(v[3 * i], v[3 * i + 1], v[3 * i + 2]).dot(a));
      return centre + lowest;
    }
    default: throw std::invalid_argument("geom " + std::to_string(g) + " is a plane or height field on a moving body: no lowest point");
  }
}

GroundTrack trackGround(const mjModel& model, const Trajectory& t, const GroundSetup& ground) {
  sim::ModelCopy copy(model, "the checked model");
  std::vector<int> qpos_adr;
  for (const JointBinding& b : t.joints) qpos_adr.push_back(b.qpos_adr);
  const int frames = t.frameCount(), feet = static_cast<int>(ground.feet.size());
  GroundTrack track;
  track.geom_height_m.setConstant(frames, static_cast<int>(ground.robot_geoms.size()), NAN);
  track.foot_height_m.setConstant(frames, feet, NAN);
  track.p_floor_site_m.assign(static_cast<size_t>(feet), Eigen::Matrix<double, Eigen::Dynamic, 3>::Constant(frames, 3, NAN));
  const mjModel* m = copy.model();
  const mjData* d = copy.data();
  const int floor = ground.floor_geom;
  for (int k = 0; k < frames; ++k) {
    if (!t.q.row(k).allFinite()) continue;
    copy.setQposAt(qpos_adr, &t.q(k, 0));
    for (size_t i = 0; i < ground.robot_geoms.size(); ++i)
      track.geom_height_m(k, static_cast<int>(i)) = lowestPointAboveFloor_m(*m, *d, ground.robot_geoms[i], floor);
    const Matrix3d R_world_floor = Map<const RowMat>(d->geom_xmat + 9 * floor);
    const Vector3d p_world_floor = Map<const Vector3d>(d->geom_xpos + 3 * floor);
    for (int f = 0; f < feet; ++f) {
      const GroundFoot& foot = ground.feet[static_cast<size_t>(f)];
      double lowest = INFINITY;
      for (int g : foot.geoms) lowest = std::min(lowest, lowestPointAboveFloor_m(*m, *d, g, floor));
      track.foot_height_m(k, f) = lowest;
      const Vector3d p_world_site = Map<const Vector3d>(d->site_xpos + 3 * foot.site);
      track.p_floor_site_m[static_cast<size_t>(f)].row(k) = (R_world_floor.transpose() * (p_world_site - p_world_floor)).transpose();
    }
  }
  return track;
}

const GroundTrack& groundTrackOf(const CheckInput& in, std::optional<GroundTrack>& own) {
  if (in.ground_track) return *in.ground_track;
  return own.emplace(trackGround(*in.model, *in.trajectory, *in.ground));
}

}  // namespace mmmsim::validate

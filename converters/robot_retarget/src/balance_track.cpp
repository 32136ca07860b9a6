// CoM and support polygons of a solved pass (see balance_track.hpp).
#include "balance_track.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <limits>

#include "com_path.hpp"

namespace mmmsim::converters::robot_retarget_detail {

using RowMat3 = Eigen::Matrix<double, 3, 3, Eigen::RowMajor>;

void footprint(const mjModel& m, const mjData& d, const Foot& foot, std::vector<Eigen::Vector2d>& out) {
  for (int g : foot.geoms) {
    const Eigen::Vector3d p = Eigen::Map<const Eigen::Vector3d>(d.geom_xpos + 3 * g);
    const Eigen::Map<const RowMat3> R(d.geom_xmat + 9 * g);
    const double* size = m.geom_size + 3 * g;
    switch (m.geom_type[g]) {
      case mjGEOM_CAPSULE:
      case mjGEOM_CYLINDER:
        for (double s : {-1.0, 1.0}) out.push_back((p + s * size[1] * R.col(2)).head<2>());
        break;
      case mjGEOM_BOX: {
        // the four corners on the side facing the floor
        Eigen::Vector3d corners[8];
        double lowest = std::numeric_limits<double>::infinity();
        for (int c = 0; c < 8; ++c) {
          corners[c] = p + R * Eigen::Vector3d((c & 1 ? 1 : -1) * size[0], (c & 2 ? 1 : -1) * size[1], (c & 4 ? 1 : -1) * size[2]);
          lowest = std::min(lowest, corners[c].z());
        }
        for (const auto& c : corners)
          if (c.z() < lowest + size[2]) out.push_back(c.head<2>());
        break;
      }
      default: out.push_back(p.head<2>());
    }
  }
}

BalanceTrack trackBalance(const Setup& s, const std::vector<Eigen::VectorXd>& x, const std::vector<std::vector<char>>& stance,
                          const std::vector<double>& t_s) {
  const mjModel* m = s.model->get();
  sim::Data data(*s.model);
  mjData* d = data.get();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = m->qpos0[i];
  const int root = m->body_rootid[s.pelvis_body];
  BalanceTrack tr;
  const size_t n = x.size();
  tr.support.resize(n);
  std::vector<Eigen::Vector2d> points;
  for (size_t k = 0; k < n; ++k) {
    for (size_t i = 0; i < s.qpos_adr.size(); ++i) d->qpos[s.qpos_adr[i]] = x[k][static_cast<Eigen::Index>(i)];
    mj_kinematics(m, d);
    mj_comPos(m, d);
    tr.com_xy_m.emplace_back(d->subtree_com[3 * root], d->subtree_com[3 * root + 1]);
    tr.com_height_m.push_back(d->subtree_com[3 * root + 2] - s.floor_z_m);
    points.clear();
    for (size_t f = 0; f < s.feet.size(); ++f)
      if (stance[f][k]) footprint(*m, *d, s.feet[f], points);
    tr.support[k] = supportPolygon(points);
  }
  const std::vector<Eigen::Vector2d> zmp = cartTableZmp(t_s, tr.com_xy_m, tr.com_height_m);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (size_t k = 0; k < n; ++k) {
    const bool supported = !tr.support[k].empty();
    tr.com_margin_m.push_back(supported ? tr.support[k].insideDistance(tr.com_xy_m[k]) : nan);
    tr.zmp_margin_m.push_back(supported ? tr.support[k].insideDistance(zmp[k]) : nan);
  }
  return tr;
}

}  // namespace mmmsim::converters::robot_retarget_detail

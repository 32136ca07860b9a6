#include "mmmsim/sim/self_distance.hpp"

#include <limits>

#include "mmmsim/sim/contact_tuning.hpp"

namespace mmmsim::sim {

void selfContactsCloserThan(const mjModel& m, const mjData& d, double target_m, std::vector<int>& active) {
  active.clear();
  for (int c = 0; c < d.ncon; ++c)
    if (isSelfContact(m, d.contact[c]) && d.contact[c].dist < target_m) active.push_back(c);
}

double smallestSelfDistance(const mjModel& m, const mjData& d) {
  double best = std::numeric_limits<double>::infinity();
  for (int c = 0; c < d.ncon; ++c)
    if (isSelfContact(m, d.contact[c]) && d.contact[c].dist < best) best = d.contact[c].dist;
  return best;
}

SelfDistanceGradient::SelfDistanceGradient(const mjModel& m) : jac1_(3, m.nv), jac2_(3, m.nv) {}

void SelfDistanceGradient::compute(const mjModel& m, const mjData& d, const mjContact& con, const std::vector<int>& dof_adr,
                                   Eigen::VectorXd& gradient) {
  const Eigen::Vector3d normal(con.frame[0], con.frame[1], con.frame[2]);
  const Eigen::Vector3d mid(con.pos[0], con.pos[1], con.pos[2]);
  const Eigen::Vector3d p1 = mid - 0.5 * con.dist * normal, p2 = mid + 0.5 * con.dist * normal;
  mj_jac(&m, &d, jac1_.data(), nullptr, p1.data(), m.geom_bodyid[con.geom1]);
  mj_jac(&m, &d, jac2_.data(), nullptr, p2.data(), m.geom_bodyid[con.geom2]);
  gradient.resize(static_cast<Eigen::Index>(dof_adr.size()));
  for (size_t i = 0; i < dof_adr.size(); ++i)
    gradient[static_cast<Eigen::Index>(i)] = normal.dot(jac2_.col(dof_adr[i]) - jac1_.col(dof_adr[i]));
}

}  // namespace mmmsim::sim

#include "mmmsim/converters/soechting_flanders.hpp"

#include <cmath>

namespace mmmsim::converters {
namespace {
constexpr double kDeg = M_PI / 180.0;
double eval(const LinearFit& f, double u, double psi) { return f.c0 + f.c1 * u + f.c2 * psi; }
}  // namespace

ArmPosturePrediction predictArmPosture(const Eigen::Vector3d& p, int side, const SoechtingFlandersTable& t) {
  const double lateral = side == 0 ? -1.0 : 1.0;  // the arm's own side along x
  ArmPosturePrediction out;
  out.distance_cm = p.norm() / 10.0;
  out.azimuth_deg = std::atan2(lateral * p.x(), p.y()) / kDeg;
  out.elevation_deg = std::atan2(p.z(), std::hypot(p.x(), p.y())) / kDeg;
  const double R = out.distance_cm, chi = out.azimuth_deg, psi = out.elevation_deg;
  out.theta_deg = eval(t.upperarm_elevation, R, psi);
  out.eta_deg = eval(t.upperarm_yaw, chi, psi);
  out.beta_deg = eval(t.forearm_elevation, R, psi);
  out.alpha_deg = eval(t.forearm_yaw, chi, psi);
  const double th = out.theta_deg * kDeg, et = out.eta_deg * kDeg, be = out.beta_deg * kDeg, al = out.alpha_deg * kDeg;
  out.upperarm_dir = Eigen::Vector3d(lateral * std::sin(th) * std::sin(et), std::sin(th) * std::cos(et), -std::cos(th));
  out.forearm_dir = Eigen::Vector3d(lateral * std::sin(be) * std::sin(al), std::sin(be) * std::cos(al), std::cos(be));
  return out;
}

}  // namespace mmmsim::converters

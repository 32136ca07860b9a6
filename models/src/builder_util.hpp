#pragma once
// Small helpers shared by the model builders (not public API).
#include <cmath>
#include <string>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models::detail {

constexpr double kPi = 3.14159265358979323846;
inline double deg(double d) { return d * kPi / 180.0; }

/// Rounds to a 1e-12 grid (1e-9 mm): removes the 1e-17 noise of chained rotations from the MJCF
/// text without changing any value that matters.
inline double snap(double v) {
  const double r = std::round(v * 1e12) / 1e12;
  return r == 0.0 ? 0.0 : r;
}
inline Eigen::Vector3d snap(const Eigen::Vector3d& v) { return Eigen::Vector3d(snap(v.x()), snap(v.y()), snap(v.z())); }
inline Eigen::Quaterniond snap(const Eigen::Quaterniond& q) {
  Eigen::Quaterniond s(snap(q.w()), snap(q.x()), snap(q.y()), snap(q.z()));
  s.normalize();
  if (s.w() < 0 || (s.w() == 0 && s.x() < 0)) s.coeffs() = -s.coeffs();
  return s;
}

inline JointDesc hinge(std::string name, const Eigen::Vector3d& axis, double lo_rad, double hi_rad) {
  JointDesc j;
  j.name = std::move(name);
  j.type = JointType::Hinge;
  j.axis = axis;
  j.range_lo = lo_rad;
  j.range_hi = hi_rad;
  return j;
}

inline JointDesc freeHinge(std::string name, const Eigen::Vector3d& axis) {
  JointDesc j = hinge(std::move(name), axis, 0, 0);
  j.limited = false;
  return j;
}

inline JointDesc freeSlide(std::string name, const Eigen::Vector3d& axis) {
  JointDesc j;
  j.name = std::move(name);
  j.type = JointType::Slide;
  j.axis = axis;
  j.limited = false;
  return j;
}

inline GeomDesc capsule(std::string name, const Eigen::Vector3d& from, const Eigen::Vector3d& to, double r,
                        const Eigen::Vector4d& rgba) {
  GeomDesc g;
  g.name = std::move(name);
  g.type = GeomType::Capsule;
  g.size = Eigen::Vector3d(r, 0, 0);
  g.fromto = std::array<Eigen::Vector3d, 2>{from, to};
  g.rgba = rgba;
  return g;
}

inline GeomDesc box(std::string name, const Eigen::Vector3d& centre, const Eigen::Vector3d& half, const Eigen::Vector4d& rgba,
                    const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity()) {
  GeomDesc g;
  g.name = std::move(name);
  g.type = GeomType::Box;
  g.size = half;
  g.pos = centre;
  g.quat = q;
  g.rgba = rgba;
  return g;
}

inline GeomDesc sphere(std::string name, const Eigen::Vector3d& centre, double r, const Eigen::Vector4d& rgba) {
  GeomDesc g;
  g.name = std::move(name);
  g.type = GeomType::Sphere;
  g.size = Eigen::Vector3d(r, 0, 0);
  g.pos = centre;
  g.rgba = rgba;
  return g;
}

inline SiteDesc site(std::string name, const Eigen::Vector3d& pos, SiteKind kind, double r, const Eigen::Vector4d& rgba) {
  SiteDesc s;
  s.name = std::move(name);
  s.pos = pos;
  s.kind = kind;
  s.radius = r;
  s.rgba = rgba;
  return s;
}

/// Principal moments of a solid box with full edge lengths (a, b, c) [m] and mass m [kg].
inline Eigen::Vector3d boxInertia(double m, const Eigen::Vector3d& edges) {
  const Eigen::Vector3d e2 = edges.cwiseProduct(edges);
  return Eigen::Vector3d(e2.y() + e2.z(), e2.x() + e2.z(), e2.x() + e2.y()) * (m / 12.0);
}

/// Principal moments of a segment along `long_axis` (0, 1, 2) with length L, radius r: transverse
/// m·(k·L)² with radius of gyration k (Winter), or the solid cylinder's m(3r² + L²)/12 when k = 0;
/// axial m·r²/2.
inline Eigen::Vector3d segmentInertia(double m, double L, double r, int long_axis, double k = 0.0) {
  const double transverse = k > 0 ? m * (k * L) * (k * L) : m * (3 * r * r + L * L) / 12.0;
  Eigen::Vector3d I = Eigen::Vector3d::Constant(transverse);
  I[long_axis] = 0.5 * m * r * r;
  return I;
}

}  // namespace mmmsim::models::detail

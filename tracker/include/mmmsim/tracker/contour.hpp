#pragma once
// Projected contours of the hmc primitives: the gradient cue samples the gradient map at these
// points. Every primitive is placed in the world by the pose; its silhouette as seen from a camera
// is approximated by the two generator lines of a cone/cylinder (offset by the radius
// perpendicular to both the axis and the viewing direction), half circles at capsule ends and a
// circle for a sphere. Header-only so that the sampler inlines into the particle loop.
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

struct ContourOptions {
  double spacing_px = 6.0;      ///< distance between samples along a line
  int max_points_per_line = 24;
  static constexpr int points_per_circle = 16;  ///< full circle (a capsule cap gets half; an ellipsoid twice)
  double min_depth_m = 0.1;     ///< primitives closer than this to a camera are skipped
};

/// cos/sin of k·2π/n for the circle samples (no trigonometry in the hot loop).
struct UnitCircle {
  static constexpr int kMax = 64;
  double c[kMax], s[kMax];
  explicit UnitCircle(int n) {
    for (int k = 0; k < n && k < kMax; ++k) {
      c[k] = std::cos(2 * std::numbers::pi * (k + 0.5) / n);
      s[k] = std::sin(2 * std::numbers::pi * (k + 0.5) / n);
    }
  }
};

/// A primitive placed in the world.
struct PlacedPrimitive {
  Shape shape;
  Eigen::Vector3d a_m, b_m;
  double ra_m, rb_m;
  const Eigen::Matrix3d* R_world_segment = nullptr;  ///< ellipsoid axes
  Eigen::Vector3d radii_m = Eigen::Vector3d::Zero();
  bool cap0 = true;  ///< capsules: sample the end cap at a
};

inline PlacedPrimitive place(const Primitive& p, const HmcPose& pose) {
  const int s = static_cast<int>(p.segment);
  const Eigen::Matrix3d& R = pose.R_world_segment[s];
  const Eigen::Vector3d& t = pose.p_world_segment_m[s];
  return {p.shape, R * p.p0_seg_m + t, R * p.p1_seg_m + t, p.r0_m, p.r1_m, &R, p.radii_m, p.cap0};
}

/// The rim of an ellipsoid seen from `eye` (the curve where the view ray grazes it, for the
/// direction to its centre): centre + R·S·(cos t·e1 + sin t·e2) with e1, e2 ⊥ S⁻¹·Rᵀ·view.
inline void ellipsoidRimBasis(const PlacedPrimitive& p, const Eigen::Vector3d& eye, Eigen::Vector3d& u1_world, Eigen::Vector3d& u2_world) {
  const Eigen::Vector3d view = p.a_m - eye;
  const Eigen::Vector3d v_seg = p.R_world_segment->transpose() * view;
  Eigen::Vector3d w = v_seg.cwiseQuotient(p.radii_m);
  w.normalize();
  Eigen::Vector3d e1 = std::abs(w.z()) < 0.9 ? w.cross(Eigen::Vector3d::UnitZ()) : w.cross(Eigen::Vector3d::UnitX());
  e1.normalize();
  const Eigen::Vector3d e2 = w.cross(e1);
  u1_world = *p.R_world_segment * e1.cwiseProduct(p.radii_m);
  u2_world = *p.R_world_segment * e2.cwiseProduct(p.radii_m);
}

/// Calls sink(Eigen::Vector2d pixel) for the contour samples of one placed primitive.
template <class Sink>
void forEachContourPoint(const PlacedPrimitive& p, const PinholeCamera& cam, const ContourOptions& o, Sink&& sink) {
  double za = 0, zb = 0;
  const Eigen::Vector2d ca = cam.project(p.a_m, &za);
  if (za < o.min_depth_m) return;
  // Full circles come from a table; half circles (capsule caps) rotate a half table by (cos, sin)
  // of their start angle.
  static const UnitCircle full(ContourOptions::points_per_circle);
  static const UnitCircle twice(2 * ContourOptions::points_per_circle);
  auto circle = [&](const Eigen::Vector2d& c, double r_px) {
    const int n = ContourOptions::points_per_circle;
    for (int k = 0; k < n; ++k) sink(Eigen::Vector2d(c.x() + r_px * full.c[k], c.y() + r_px * full.s[k]));
  };
  // Half circle starting at the direction (cs, sn), turning by +π.
  auto half = [&](const Eigen::Vector2d& c, double r_px, double cs, double sn) {
    const int n = ContourOptions::points_per_circle;
    for (int k = 0; k < n / 2; ++k) {
      // Angles (k + 0.5)·π/(n/2) = (k + 0.5)·2π/n: the first half of the full table.
      const double x = full.c[k], y = full.s[k];
      sink(Eigen::Vector2d(c.x() + r_px * (cs * x - sn * y), c.y() + r_px * (sn * x + cs * y)));
    }
  };
  if (p.shape == Shape::Sphere) {
    const double d = (p.a_m - cam.p_world_centre_m).norm();
    const double r_px = cam.fx * p.ra_m / std::sqrt(std::max(1e-9, d * d - p.ra_m * p.ra_m));
    circle(ca, r_px);
    return;
  }
  if (p.shape == Shape::Ellipsoid) {
    Eigen::Vector3d u1, u2;
    ellipsoidRimBasis(p, cam.p_world_centre_m, u1, u2);
    const int n = 2 * ContourOptions::points_per_circle;
    for (int k = 0; k < n; ++k) sink(cam.project(p.a_m + twice.c[k] * u1 + twice.s[k] * u2));
    return;
  }
  const Eigen::Vector2d cb = cam.project(p.b_m, &zb);
  if (zb < o.min_depth_m) return;
  const Eigen::Vector3d axis = p.b_m - p.a_m;
  const Eigen::Vector3d view = 0.5 * (p.a_m + p.b_m) - cam.p_world_centre_m;
  Eigen::Vector3d n = axis.cross(view);
  const double nn = n.norm();
  if (nn < 1e-12) {  // looking straight along the axis: the outline is the nearer end's circle
    circle(za < zb ? ca : cb, cam.fx * std::max(p.ra_m, p.rb_m) / std::min(za, zb));
    return;
  }
  n /= nn;
  for (int sign = -1; sign <= 1; sign += 2) {
    const Eigen::Vector2d u0 = cam.project(p.a_m + sign * p.ra_m * n);
    const Eigen::Vector2d u1 = cam.project(p.b_m + sign * p.rb_m * n);
    const double len = (u1 - u0).norm();
    const int count = std::clamp(static_cast<int>(len / o.spacing_px), 2, o.max_points_per_line);
    for (int k = 0; k < count; ++k) sink(Eigen::Vector2d(u0 + (u1 - u0) * ((k + 0.5) / count)));
  }
  if (p.shape == Shape::Capsule) {
    Eigen::Vector2d d = cb - ca;
    const double len = d.norm();
    d = len > 1e-9 ? Eigen::Vector2d(d / len) : Eigen::Vector2d(1, 0);
    // The cap at b spans from −90° to +90° around the axis direction d, the cap at a the other half.
    half(cb, cam.fx * p.rb_m / zb, d.y(), -d.x());
    if (p.cap0) half(ca, cam.fx * p.ra_m / za, -d.y(), d.x());
  }
}

/// The contour samples of the whole model.
template <class Sink>
void forEachContourPoint(const HmcGeometry& g, const HmcPose& pose, const PinholeCamera& cam, const ContourOptions& o, Sink&& sink) {
  for (const Primitive& prim : g.primitives)
    if (prim.contour) forEachContourPoint(place(prim, pose), cam, o, sink);
}

}  // namespace mmmsim::tracker

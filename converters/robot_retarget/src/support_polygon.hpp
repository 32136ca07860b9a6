#pragma once
// Support polygons on the floor (x, y of the robot's world, metres): the convex hull of the stance
// feet's footprints and the signed distance of a point inside it — the static balance criterion
// (the centre of mass's projection inside the polygon with a margin) and the cart-table ZMP's.
#include <Eigen/Core>
#include <vector>

namespace mmmsim::converters::robot_retarget_detail {

/// A convex polygon as half-planes n·p ≤ b (n outward, unit). Empty: no support (flight).
struct SupportPolygon {
  std::vector<Eigen::Vector2d> vertices;  ///< counter-clockwise
  std::vector<Eigen::Vector2d> normals;   ///< per edge (vertex i → i+1)
  std::vector<double> offsets;            ///< per edge: b
  bool empty() const { return vertices.empty(); }
  /// min over edges of b − n·p: > 0 inside (the distance to the boundary), < 0 outside (the
  /// distance to the farthest violated edge's line). +∞ for an empty polygon.
  double insideDistance(const Eigen::Vector2d& p) const;
};

/// The support polygon of points: core's convex hull (the one BALANCE uses) as half-planes, for the
/// balance correction's linear constraints; fewer than three distinct points give a polygon with a
/// zero-area hull whose insideDistance is ≤ 0 everywhere.
SupportPolygon supportPolygon(const std::vector<Eigen::Vector2d>& points);

}  // namespace mmmsim::converters::robot_retarget_detail

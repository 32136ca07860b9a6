#pragma once
// Convex polygons in the plane: the hull of a point set and a point's signed distance to it. The
// support polygons of BALANCE (validate) and of the balance correction (converters/robot_retarget)
// are both this hull of the stance feet's contact points.
#include <Eigen/Core>
#include <vector>

namespace mmmsim {

/// Indices of the convex hull of `points`, counter-clockwise, collinear points dropped (Andrew's
/// monotone chain). One index for coincident points, two for collinear ones.
std::vector<int> convexHull(const std::vector<Eigen::Vector2d>& points);

/// Signed distance [same unit as the points] of `p` to the boundary of the convex polygon `ccw`
/// (counter-clockwise, as convexHull returns): positive inside, negative outside. A polygon of one
/// point or of two points (a segment) has no inside: minus the distance to it. NaN for none.
double signedDistanceInside(const std::vector<Eigen::Vector2d>& ccw, const Eigen::Vector2d& p);

}  // namespace mmmsim

#include "mmmsim/tracker/cues.hpp"

#include <algorithm>
#include <cmath>

namespace mmmsim::tracker {

namespace {

// (1 − g)² for the 8-bit gradient values.
struct GradientCostTable {
  std::array<float, 256> cost;
  GradientCostTable() {
    for (int i = 0; i < 256; ++i) {
      const double g = i / 255.0;
      cost[i] = static_cast<float>((1.0 - g) * (1.0 - g));
    }
  }
};
const GradientCostTable kTable;

}  // namespace

double evaluateEnergy(const HmcGeometry& g, const HmcPose& pose, const FrameObservation& frame, const CueOptions& o, EnergyParts* parts) {
  EnergyParts e;
  if (o.gradient) {
    double sum = 0;
    int count = 0;
    for (int c = 0; c < 2; ++c) {
      const GradientMap& map = frame.gradient[c];
      const PinholeCamera& cam = frame.rig->camera[c];
      forEachContourPoint(g, pose, cam, o.contour, [&](const Eigen::Vector2d& px) {
        sum += kTable.cost[map.at(px.x(), px.y())];
        ++count;
      });
    }
    e.contour_points = count;
    e.gradient = count > 0 ? sum / count : 1.0;
    e.total += o.gradient_weight * e.gradient;
  }
  if (o.distance) {
    const auto points = entityPoints(pose);
    const double inv_var = 1.0 / (o.distance_sigma_m * o.distance_sigma_m);
    for (int i = 0; i < kEntityCount; ++i)
      if (frame.measurement.valid[i]) e.distance += (points[i] - frame.measurement.p_world_m[i]).squaredNorm() * inv_var;
    e.total += e.distance;
  }
  if (o.upright_sigma_rad > 0) {
    const double cos_tilt = std::clamp(pose.R(Segment::Torso)(2, 2), -1.0, 1.0);
    const double tilt = std::acos(cos_tilt) / o.upright_sigma_rad;
    e.prior = tilt * tilt;
    e.total += e.prior;
  }
  if (parts) *parts = e;
  return e.total;
}

}  // namespace mmmsim::tracker

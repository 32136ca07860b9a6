// Body height from marker distances on rigid model bodies (see estimateHeight in fit.hpp).
#include <algorithm>
#include <cmath>

#include "capture_markers.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"

namespace mmmsim::markerfit {
namespace {
double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const auto mid = v.begin() + static_cast<long>(v.size() / 2);
  std::nth_element(v.begin(), mid, v.end());
  return *mid;
}
}  // namespace

double estimateHeight(const c3d::Capture& capture, const MarkerSet& set) {
  models::MmmParams params;
  params.height_m = 1.0;
  params.allowed_collisions = false;
  const sim::Model model = sim::Model::fromDescription(models::buildMmm(params));
  sim::Data data(model);
  std::vector<double> q0(static_cast<size_t>(model.nq()), 0.0);
  data.setQpos(q0.data());
  const detail::MappedMarkers mapped = detail::mapMarkers(capture, set);
  const int n = static_cast<int>(mapped.markers.size());
  std::vector<int> site(static_cast<size_t>(n)), body(static_cast<size_t>(n));
  for (int k = 0; k < n; ++k) {
    site[static_cast<size_t>(k)] = model.requireSite(mapped.markers[static_cast<size_t>(k)].site);
    body[static_cast<size_t>(k)] = model->site_bodyid[site[static_cast<size_t>(k)]];
  }
  // Subsample long captures: the median needs a few hundred frames at most.
  const long frames = capture.frameCount();
  const long step = std::max<long>(1, frames / 400);
  std::vector<double> ratios;
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      if (body[static_cast<size_t>(a)] != body[static_cast<size_t>(b)]) continue;
      const Eigen::Map<const Eigen::Vector3d> pa(data->site_xpos + 3 * site[static_cast<size_t>(a)]);
      const Eigen::Map<const Eigen::Vector3d> pb(data->site_xpos + 3 * site[static_cast<size_t>(b)]);
      const double model_dist = (pa - pb).norm();  // metres at H = 1 m
      if (model_dist < 0.04) continue;
      std::vector<double> d_mm;
      for (long f = 0; f < frames; f += step) {
        const auto xa = capture.positionMm(f, mapped.points[static_cast<size_t>(a)]);
        const auto xb = capture.positionMm(f, mapped.points[static_cast<size_t>(b)]);
        if (xa && xb) d_mm.push_back((*xa - *xb).norm());
      }
      if (d_mm.size() < 5) continue;
      ratios.push_back(median(d_mm) * 1e-3 / model_dist);
    }
  }
  if (ratios.size() < 3) return 0.0;
  return median(ratios);
}

}  // namespace mmmsim::markerfit

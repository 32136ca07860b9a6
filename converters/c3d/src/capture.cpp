#include <cmath>

#include "mmmsim/converters/c3d/capture.hpp"

namespace mmmsim::c3d {

std::optional<long> Capture::frameIndex(long frame_number) const {
  if (frame_number < first_frame || frame_number > last_frame) return std::nullopt;
  return frame_number - first_frame;
}

int Capture::pointIndex(std::string_view label) const {
  for (std::size_t i = 0; i < labels.size(); ++i)
    if (labels[i] == label) return static_cast<int>(i);
  return -1;
}

std::optional<Eigen::Vector3d> Capture::positionMm(long frame_index, int point) const {
  const PointSample& s = sample(frame_index, point);
  if (!s.seen()) return std::nullopt;
  return s.p_lab_mm.cast<double>();
}

double Capture::residualMm(const PointSample& s) const {
  if (!s.seen()) return -1.0;
  return (s.residual_word & 0xff) * std::fabs(static_cast<double>(point_scale)) * mm_per_unit;
}

std::size_t Capture::unseenCount() const {
  std::size_t n = 0;
  for (const PointSample& s : samples) n += s.seen() ? 0 : 1;
  return n;
}

}  // namespace mmmsim::c3d

#include "mmmsim/converters/layout_ranges.hpp"

#include <stdexcept>

namespace mmmsim::converters {

std::vector<AngleRange> layoutRanges(const JointLayout& layout, const models::ModelDescription& d) {
  std::vector<AngleRange> out(static_cast<size_t>(layout.dof()));
  for (int i = 0; i < layout.dof(); ++i) {
    const int q = d.jointIndex(layout.componentName(i));
    if (q < 0) throw std::invalid_argument("model '" + d.name() + "' has no joint " + layout.componentName(i));
    const models::JointDesc& j = d.joint(q);
    if (layout.componentKind(i) == JointKind::Rotation && j.type == models::JointType::Hinge && j.limited)
      out[static_cast<size_t>(i)] = {j.range_lo, j.range_hi};
  }
  return out;
}

HmcRanges hmcProjectionRanges(const models::ModelDescription& mmm) {
  const std::vector<AngleRange> r = layoutRanges(*mmmLayout(), mmm);
  const JointLayout& h = *hmcLayout();
  const JointLayout& m = *mmmLayout();
  HmcRanges out{};
  for (const char* j : {"LS", "RS"})
    for (int k = 0; k < 3; ++k) out[static_cast<size_t>(h.at(j).offset + k)] = r[static_cast<size_t>(m.at(j).offset + k)];
  return out;
}

}  // namespace mmmsim::converters

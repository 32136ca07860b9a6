#include "mmmsim/validate/violation_log.hpp"

#include <algorithm>
#include <tuple>

namespace mmmsim::validate {

void ViolationLog::add(const Violation& v) {
  for (Violation& o : open_) {
    if (!o.sameSubject(v)) continue;
    if (v.frame_first <= o.frame_last + 1 && v.frame_last >= o.frame_first - 1) {
      o.frame_first = std::min(o.frame_first, v.frame_first);
      o.frame_last = std::max(o.frame_last, v.frame_last);
      o.between_frames = o.between_frames && v.between_frames;
      if (v.excess > o.excess) {
        o.value = v.value;
        o.limit = v.limit;
        o.excess = v.excess;
        o.frame_worst = v.frame_worst;
        o.worst_fraction = v.worst_fraction;
      }
      return;
    }
    closed_.push_back(std::move(o));
    o = v;
    return;
  }
  open_.push_back(v);
}

std::vector<Violation> ViolationLog::finish() {
  for (Violation& o : open_) closed_.push_back(std::move(o));
  open_.clear();
  std::vector<Violation> out = std::move(closed_);
  closed_.clear();
  std::stable_sort(out.begin(), out.end(), [](const Violation& a, const Violation& b) {
    return std::tuple(a.frame_first, static_cast<int>(a.code), a.joint, a.geom_a, a.geom_b, a.site) <
           std::tuple(b.frame_first, static_cast<int>(b.code), b.joint, b.geom_a, b.geom_b, b.site);
  });
  return out;
}

}  // namespace mmmsim::validate

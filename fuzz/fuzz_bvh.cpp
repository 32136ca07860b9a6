// libFuzzer target for the BVH reader: any input must either parse or throw InputError (any other
// exception, a crash, a sanitizer report, a hang or a huge allocation is a bug). What parses is
// run through the forward kinematics, the unit guess and — when a built-in skeleton mapping fits —
// the BVH → MMM conversion (which may refuse with InputError, e.g. for a degenerate rest pose).
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_fk.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/converters/bvh_to_mmm.hpp"
#include "mmmsim/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmmsim::converters;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  BvhMotion m;
  try {
    m = parseBvh(text, "fuzz-input");
  } catch (const mmmsim::InputError&) {
    return 0;
  }
  if (m.values.cols() != m.skeleton.channel_count || m.skeleton.joints.empty()) __builtin_trap();
  BvhPose pose;
  for (int f = 0; f < m.frameCount() && f < 4; ++f) bvhForwardKinematics(m.skeleton, m.values.row(f).data(), pose);
  (void)bvhGuessUnit(m.skeleton, mmmsim::Axis::Y);
  try {
    const BvhSkeletonMapping mapping = detectBvhMapping(m.skeleton, "fuzz-input");
    if (m.frameCount() > 64) m.values.conservativeResize(64, m.values.cols());
    (void)bvhToMmm(m, mapping, {}, "fuzz-input");
  } catch (const mmmsim::InputError&) {
  }
  return 0;
}

// libFuzzer target for the KIT MMM XML reader: any input must either parse or throw InputError.
// What parses must survive write → read losslessly (the same names and bit-identical numbers)
// and map to an MMM motion.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string_view>

#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/kit_xml.hpp"
#include "mmmsim/core/error.hpp"

namespace {
bool same(const mmmsim::FrameMatrix& a, const mmmsim::FrameMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmmsim::converters;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  KitMotion m;
  try {
    m = parseKitXml(text, "fuzz-input");
  } catch (const mmmsim::InputError&) {
    return 0;
  }
  (void)kitToMmm(m);
  const std::string written = formatKitXml(m);        // throws = bug (everything read is finite)
  const KitMotion again = parseKitXml(written, "fuzz-rewritten");  // throws = bug
  if (again.name != m.name || again.model_file != m.model_file || again.joint_order != m.joint_order ||
      again.comments != m.comments || again.height_m != m.height_m || again.mass_kg != m.mass_kg ||
      again.timesteps_s != m.timesteps_s || !same(again.root_position_mm, m.root_position_mm) ||
      !same(again.root_rotation_rad, m.root_rotation_rad) || !same(again.joint_position_rad, m.joint_position_rad) ||
      !same(again.joint_velocity, m.joint_velocity) || !same(again.joint_acceleration, m.joint_acceleration))
    __builtin_trap();
  return 0;
}

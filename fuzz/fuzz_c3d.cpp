// libFuzzer target for the C3D reader: any input must either decode or throw InputError (any
// other exception, a crash, a sanitizer report, a hang or a huge allocation is a bug). Inputs
// that decode are written back in their own encoding and must decode again to the same shape.
#include <cstddef>
#include <cstdint>
#include <span>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace mmmsim::c3d;
  Capture capture;
  try {
    capture = parseC3d(std::span<const std::uint8_t>(data, size), "fuzz-input");
  } catch (const mmmsim::InputError&) {
    return 0;
  }
  // Touch what users touch.
  for (long f = 0; f < capture.frameCount() && f < 4; ++f)
    for (int p = 0; p < capture.pointCount(); ++p) (void)capture.positionMm(f, p), (void)capture.residualMm(capture.sample(f, p));
  (void)subjectNames(capture);
  std::string bytes;
  try {
    bytes = encodeC3d(capture, {capture.processor, capture.storage});
  } catch (const mmmsim::UsageError&) {
    return 0;  // e.g. a float too large for a VAX F-float, an entry over 32767 bytes
  }
  const Capture again = parseC3d(std::string_view(bytes), "fuzz-rewritten");  // throws = bug
  if (again.labels != capture.labels || again.samples.size() != capture.samples.size() || again.first_frame != capture.first_frame)
    __builtin_trap();
  return 0;
}

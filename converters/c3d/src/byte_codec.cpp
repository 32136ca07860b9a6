#include "byte_codec.hpp"

#include "mmmsim/core/error.hpp"

namespace mmmsim::c3d {

std::string toString(Processor processor) {
  switch (processor) {
    case Processor::Intel: return "Intel";
    case Processor::Dec: return "DEC";
    case Processor::Mips: return "MIPS";
  }
  return "?";
}

std::string toString(Storage storage) { return storage == Storage::Integer ? "integer" : "float"; }

namespace detail {

std::int16_t decodeInt16(const std::uint8_t* p, Processor processor) {
  return processor == Processor::Mips ? decodeInt16<Processor::Mips>(p) : decodeInt16<Processor::Intel>(p);
}

float decodeFloat(const std::uint8_t* p, Processor processor) {
  switch (processor) {
    case Processor::Intel: return decodeFloat<Processor::Intel>(p);
    case Processor::Dec: return decodeFloat<Processor::Dec>(p);
    case Processor::Mips: return decodeFloat<Processor::Mips>(p);
  }
  return 0.0f;
}

void encodeInt16(std::int16_t value, Processor processor, std::uint8_t* out) {
  const auto v = static_cast<std::uint16_t>(value);
  if (processor == Processor::Mips) {
    out[0] = static_cast<std::uint8_t>(v >> 8);
    out[1] = static_cast<std::uint8_t>(v & 0xff);
  } else {
    out[0] = static_cast<std::uint8_t>(v & 0xff);
    out[1] = static_cast<std::uint8_t>(v >> 8);
  }
}

namespace {
std::uint32_t vaxBitsOf(float value) {
  if (!std::isfinite(value)) throw UsageError("C3D writer: a DEC (VAX F) float cannot hold " + std::to_string(value));
  if (value == 0.0f) return 0;
  int exponent = 0;
  const double fraction = std::frexp(static_cast<double>(std::fabs(value)), &exponent);  // [0.5, 1)
  const int vax_exponent = exponent + 128;
  if (vax_exponent > 255) throw UsageError("C3D writer: " + std::to_string(value) + " is too large for a DEC (VAX F) float");
  if (vax_exponent < 1) return 0;
  const auto mantissa = static_cast<std::uint32_t>(std::ldexp(fraction * 2.0 - 1.0, 23));
  return (std::signbit(value) ? 0x80000000u : 0u) | static_cast<std::uint32_t>(vax_exponent) << 23 | (mantissa & 0x7fffffu);
}
}  // namespace

void encodeFloat(float value, Processor processor, std::uint8_t* out) {
  if (processor == Processor::Dec) {
    const std::uint32_t bits = vaxBitsOf(value);
    const std::uint32_t high = bits >> 16, low = bits & 0xffffu;
    out[0] = static_cast<std::uint8_t>(high & 0xff);
    out[1] = static_cast<std::uint8_t>(high >> 8);
    out[2] = static_cast<std::uint8_t>(low & 0xff);
    out[3] = static_cast<std::uint8_t>(low >> 8);
    return;
  }
  const auto bits = std::bit_cast<std::uint32_t>(value);
  for (int i = 0; i < 4; ++i) {
    const int shift = processor == Processor::Mips ? 8 * (3 - i) : 8 * i;
    out[i] = static_cast<std::uint8_t>((bits >> shift) & 0xff);
  }
}

bool processorFromByte(std::uint8_t byte, Processor& processor) {
  if (byte < 84 || byte > 86) return false;
  processor = static_cast<Processor>(byte);
  return true;
}

void ByteView::require(std::size_t offset, std::size_t count, std::string_view what) const {
  if (offset <= bytes_.size() && count <= bytes_.size() - offset) return;
  fail(offset, "file ends: " + std::string(what) + " needs " + std::to_string(count) + " bytes here, but the file has only " +
                   std::to_string(bytes_.size()) + " bytes (truncated?)");
}

void ByteView::fail(std::size_t offset, const std::string& message) const {
  throw InputError(source_, 0, 0, "byte " + std::to_string(offset) + ": " + message);
}

}  // namespace detail
}  // namespace mmmsim::c3d

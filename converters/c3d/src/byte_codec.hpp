#pragma once
// Private: 16-bit integers and 32-bit floats in the three C3D processor encodings, and a
// bounds-checked view of the input whose errors name the file and the byte offset.
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <string_view>

#include "mmmsim/converters/c3d/encoding.hpp"

namespace mmmsim::c3d::detail {

inline constexpr std::size_t kBlockBytes = 512;

/// VAX F-float bits (sign 31, exponent 30..23 with bias 128, 0.1fraction) to a float. Exponent 0
/// is zero, or the reserved operand (returned as NaN) when the sign is set.
inline float vaxBitsToFloat(std::uint32_t bits) {
  const std::uint32_t exponent = (bits >> 23) & 0xffu;
  const bool negative = (bits >> 31) != 0;
  if (exponent == 0) return negative ? std::nanf("") : 0.0f;
  const double fraction = 1.0 + static_cast<double>(bits & 0x7fffffu) / 8388608.0;
  const double value = std::ldexp(fraction, static_cast<int>(exponent) - 129);
  return static_cast<float>(negative ? -value : value);
}

template <Processor P>
inline std::int16_t decodeInt16(const std::uint8_t* p) {
  const auto v = P == Processor::Mips ? static_cast<std::uint16_t>((p[0] << 8) | p[1])
                                      : static_cast<std::uint16_t>(p[0] | (p[1] << 8));
  return static_cast<std::int16_t>(v);
}

template <Processor P>
inline float decodeFloat(const std::uint8_t* p) {
  if constexpr (P == Processor::Intel) {
    const std::uint32_t bits = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8 | std::uint32_t(p[2]) << 16 | std::uint32_t(p[3]) << 24;
    return std::bit_cast<float>(bits);
  } else if constexpr (P == Processor::Mips) {
    const std::uint32_t bits = std::uint32_t(p[3]) | std::uint32_t(p[2]) << 8 | std::uint32_t(p[1]) << 16 | std::uint32_t(p[0]) << 24;
    return std::bit_cast<float>(bits);
  } else {
    // Two little-endian 16-bit words, the one with sign and exponent first.
    const std::uint32_t high = std::uint32_t(p[0]) | std::uint32_t(p[1]) << 8;
    const std::uint32_t low = std::uint32_t(p[2]) | std::uint32_t(p[3]) << 8;
    return vaxBitsToFloat(high << 16 | low);
  }
}

std::int16_t decodeInt16(const std::uint8_t* p, Processor processor);
float decodeFloat(const std::uint8_t* p, Processor processor);

void encodeInt16(std::int16_t value, Processor processor, std::uint8_t* out);
/// Throws UsageError for values a VAX F-float cannot hold (non-finite, |v| >= 2^127); values
/// below its range (|v| < 2^-128) become 0.
void encodeFloat(float value, Processor processor, std::uint8_t* out);

/// Processor from the parameter header byte; false when it is none of 84, 85, 86.
bool processorFromByte(std::uint8_t byte, Processor& processor);

/// The input bytes with bounds checks; failures throw InputError "source: byte N: message".
class ByteView {
 public:
  ByteView(std::span<const std::uint8_t> bytes, const std::string& source) : bytes_(bytes), source_(source) {}

  std::size_t size() const { return bytes_.size(); }
  const std::uint8_t* at(std::size_t offset) const { return bytes_.data() + offset; }
  const std::string& source() const { return source_; }
  Processor processor() const { return processor_; }
  void setProcessor(Processor processor) { processor_ = processor; }

  /// Throws unless `count` bytes starting at `offset` are inside the file.
  void require(std::size_t offset, std::size_t count, std::string_view what) const;
  [[noreturn]] void fail(std::size_t offset, const std::string& message) const;

  std::uint8_t u8(std::size_t offset, std::string_view what) const {
    require(offset, 1, what);
    return bytes_[offset];
  }
  std::int8_t i8(std::size_t offset, std::string_view what) const { return static_cast<std::int8_t>(u8(offset, what)); }
  std::int16_t i16(std::size_t offset, std::string_view what) const {
    require(offset, 2, what);
    return decodeInt16(at(offset), processor_);
  }
  std::uint16_t u16(std::size_t offset, std::string_view what) const { return static_cast<std::uint16_t>(i16(offset, what)); }
  float f32(std::size_t offset, std::string_view what) const {
    require(offset, 4, what);
    return decodeFloat(at(offset), processor_);
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::string source_;
  Processor processor_ = Processor::Intel;
};

}  // namespace mmmsim::c3d::detail

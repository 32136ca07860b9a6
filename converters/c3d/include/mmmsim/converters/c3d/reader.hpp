#pragma once
// Reading C3D files (all three processor types, integer and float storage).
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "mmmsim/converters/c3d/capture.hpp"

namespace mmmsim::c3d {

/// Decodes a whole C3D file held in memory. `source` names it in messages. Throws
/// mmmsim::InputError ("source: byte N: …" or naming the parameter) when the file is not C3D,
/// truncated or inconsistent. Every count is checked against the byte size before anything is
/// allocated, so memory use is bounded by a small multiple of the input size.
Capture parseC3d(std::span<const std::uint8_t> bytes, const std::string& source);
Capture parseC3d(std::string_view bytes, const std::string& source);

/// Reads and decodes a file; throws InputError naming it.
Capture readC3d(const std::filesystem::path& path);

}  // namespace mmmsim::c3d

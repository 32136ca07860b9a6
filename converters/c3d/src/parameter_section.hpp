#pragma once
// Private: decoding and encoding the parameter section (groups and parameters linked by each
// entry's offset pointer).
#include <cstddef>
#include <string>

#include "byte_codec.hpp"
#include "mmmsim/converters/c3d/parameters.hpp"

namespace mmmsim::c3d::detail {

/// Walks the entries that start 4 bytes after `section_offset` by following each entry's
/// offset pointer (never assuming entries are contiguous) until a zero pointer or a zero name
/// length. Each entry must end at or before the entry its pointer names, so entries never
/// overlap and the total decoded size is bounded by the file size. Parameters whose group is
/// never defined are dropped. `in` must already carry the file's processor.
ParameterSet decodeParameterSection(const ByteView& in, std::size_t section_offset);

/// The whole section: 4-byte header, groups (ids 1..n in order), parameters, the last pointer
/// 0, zero-padded to whole 512-byte blocks. Throws UsageError when something cannot be stored.
std::string encodeParameterSection(const ParameterSet& set, Processor processor);

}  // namespace mmmsim::c3d::detail

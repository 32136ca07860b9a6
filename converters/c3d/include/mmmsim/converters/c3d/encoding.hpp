#pragma once
// How a C3D file stores its numbers: the processor type (byte order and float format) and
// whether point/analog samples are 16-bit integers or 32-bit floats.
#include <cstdint>
#include <string>

namespace mmmsim::c3d {

/// Byte 4 of the parameter section header. Intel and DEC store 16-bit integers little-endian;
/// DEC stores floats as VAX F-floats (IEEE bits with swapped 16-bit halves, value/4); SGI/MIPS
/// is big-endian IEEE.
enum class Processor : std::uint8_t { Intel = 84, Dec = 85, Mips = 86 };

/// Sample storage of the data section: the sign of POINT:SCALE (positive = Integer).
enum class Storage : std::uint8_t { Integer, Float };

/// "Intel", "DEC", "MIPS".
std::string toString(Processor processor);
/// "integer", "float".
std::string toString(Storage storage);

}  // namespace mmmsim::c3d

#pragma once
// Writing C3D files in any processor type and storage (used by tests to make files in every
// encoding, and by anyone who wants to hand marker data to other tools).
#include <filesystem>
#include <string>

#include "mmmsim/converters/c3d/capture.hpp"

namespace mmmsim::c3d {

struct WriteOptions {
  Processor processor = Processor::Intel;
  Storage storage = Storage::Float;
  /// |POINT:SCALE| in mm. 0 = the capture's own scale (integer storage: only when every
  /// coordinate fits 16 bits with it), else max|coordinate| / 32000 (the C3D recommendation).
  /// When the scale changes, each residual byte is rescaled so the residual in mm is kept
  /// (camera mask unchanged).
  double scale_mm = 0.0;
  /// Zero-valued analog channels written after each frame's points (to test that readers skip
  /// them); ANALOG:USED and ANALOG:RATE are set to match.
  int analog_channels = 0;
  int analog_samples_per_frame = 1;
};

/// The file's bytes. The capture's parameters are kept; those that describe the data layout
/// (POINT:USED/SCALE/RATE/FRAMES/DATA_START/UNITS/LABELS…, ANALOG:USED/RATE, TRIAL:ACTUAL_*)
/// are set to match what is written. Points are written in mm. Throws UsageError when a value
/// cannot be stored (non-finite seen coordinate, a coordinate that does not fit 16 bits at the
/// requested scale, a label longer than 255 characters, a parameter section over 255 blocks).
std::string encodeC3d(const Capture& capture, const WriteOptions& options = {});

/// encodeC3d, written with writeFileAtomically (temporary file + rename).
void writeC3d(const std::filesystem::path& path, const Capture& capture, const WriteOptions& options = {});

}  // namespace mmmsim::c3d

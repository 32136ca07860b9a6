// C3D reader: header (block 1), parameter section (walked by offset pointers), data section.
#include <cmath>
#include <string>

#include "byte_codec.hpp"
#include "mmmsim/converters/c3d/reader.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "parameter_section.hpp"

namespace mmmsim::c3d {
namespace {
using detail::ByteView;
using detail::kBlockBytes;

/// The first 12 words of block 1 (1-based word numbers as in the C3D documentation).
struct Header {
  std::size_t parameter_block = 0;  // byte 1
  long points = 0;                  // word 2
  long analog_values_per_frame = 0; // word 3: channels x samples per frame
  long first_frame = 0;             // word 4
  long last_frame = 0;              // word 5
  int max_gap = 0;                  // word 6
  float scale = 0;                  // words 7-8
  long data_block = 0;              // word 9
  long analog_samples_per_frame = 0;// word 10
  float rate_hz = 0;                // words 11-12
};

Header readHeader(const ByteView& in) {
  Header h;
  h.parameter_block = in.u8(0, "the header");
  h.points = in.u16(2, "header word 2");
  h.analog_values_per_frame = in.u16(4, "header word 3");
  h.first_frame = in.u16(6, "header word 4");
  h.last_frame = in.u16(8, "header word 5");
  h.max_gap = in.u16(10, "header word 6");
  h.scale = in.f32(12, "header words 7-8");
  h.data_block = in.u16(16, "header word 9");
  h.analog_samples_per_frame = in.u16(18, "header word 10");
  h.rate_hz = in.f32(20, "header words 11-12");
  return h;
}

[[noreturn]] void failAt(const std::string& source, const std::string& message) { throw InputError(source, 0, 0, message); }

/// First element of a numeric parameter, or NaN when absent or not numeric.
double numberOf(const ParameterSet& set, std::string_view group, std::string_view name) {
  const Parameter* p = set.find(group, name);
  return p ? p->number(0) : std::nan("");
}

/// A 32-bit frame number stored as two 16-bit words (low, high) in TRIAL:ACTUAL_*_FIELD.
long trialField(const ParameterSet& set, std::string_view name) {
  const Parameter* p = set.find("TRIAL", name);
  if (!p || p->type != ParameterType::Int16 || p->numbers.size() < 2) return -1;
  return p->unsigned16(0) + 65536L * p->unsigned16(1);
}

double mmPerUnit(const std::string& source, const std::string& units) {
  std::string u;
  for (char c : units) u += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (u.empty() || u == "mm" || u == "millimeters" || u == "millimetres") return 1.0;
  if (u == "cm") return 10.0;
  if (u == "m" || u == "meters" || u == "metres") return 1000.0;
  if (u == "in" || u == "inch" || u == "inches") return 25.4;
  failAt(source, "POINT:UNITS is '" + units + "', not a length unit this reader knows (mm, cm, m, in)");
}

std::int16_t residualWordOf(float value) {
  if (!(value >= 0.0f)) return -1;  // negative or NaN: not seen
  if (value >= 32767.0f) return 32767;
  return static_cast<std::int16_t>(value);
}

struct DataLayout {
  std::size_t offset = 0;       // byte of frame 0
  std::size_t frame_bytes = 0;  // points and analog of one frame
};

template <Processor P, Storage S>
void decodeFrames(const ByteView& in, const DataLayout& layout, double scale_mm, double mm_per_unit, Capture& capture) {
  constexpr std::size_t word = S == Storage::Float ? 4 : 2;
  const long frames = capture.frameCount();
  const int points = capture.pointCount();
  for (long f = 0; f < frames; ++f) {
    const std::size_t frame_at = layout.offset + static_cast<std::size_t>(f) * layout.frame_bytes;
    const std::uint8_t* record = in.at(frame_at);
    PointSample* out = capture.samples.data() + static_cast<std::size_t>(f) * static_cast<std::size_t>(points);
    for (int p = 0; p < points; ++p, record += 4 * word, ++out) {
      if constexpr (S == Storage::Integer) {
        const double x = detail::decodeInt16<P>(record), y = detail::decodeInt16<P>(record + 2), z = detail::decodeInt16<P>(record + 4);
        out->p_lab_mm = Eigen::Vector3f(static_cast<float>(x * scale_mm), static_cast<float>(y * scale_mm), static_cast<float>(z * scale_mm));
        out->residual_word = detail::decodeInt16<P>(record + 6);
      } else {
        const double x = detail::decodeFloat<P>(record), y = detail::decodeFloat<P>(record + 4), z = detail::decodeFloat<P>(record + 8);
        out->p_lab_mm = Eigen::Vector3f(static_cast<float>(x * mm_per_unit), static_cast<float>(y * mm_per_unit), static_cast<float>(z * mm_per_unit));
        out->residual_word = residualWordOf(detail::decodeFloat<P>(record + 12));
      }
      if (out->seen() && !out->p_lab_mm.allFinite())
        in.fail(frame_at + static_cast<std::size_t>(p) * 4 * word,
                "frame " + std::to_string(capture.first_frame + f) + ", point '" + capture.labels[static_cast<std::size_t>(p)] +
                    "': a coordinate is not finite although the point is marked as seen");
    }
  }
}

template <Processor P>
void decodeFramesFor(Storage storage, const ByteView& in, const DataLayout& layout, double scale_mm, double mm_per_unit, Capture& capture) {
  if (storage == Storage::Integer)
    decodeFrames<P, Storage::Integer>(in, layout, scale_mm, mm_per_unit, capture);
  else
    decodeFrames<P, Storage::Float>(in, layout, scale_mm, mm_per_unit, capture);
}

}  // namespace

Capture parseC3d(std::span<const std::uint8_t> bytes, const std::string& source) {
  ByteView in(bytes, source);
  if (bytes.size() < kBlockBytes)
    in.fail(bytes.size(), "file ends: a C3D file starts with a 512-byte header block, this one has " + std::to_string(bytes.size()) + " bytes");
  if (bytes[1] != 0x50) in.fail(1, "not a C3D file: header byte 2 is " + std::to_string(bytes[1]) + ", expected 80 (0x50)");
  const std::size_t parameter_block = bytes[0];
  if (parameter_block < 2) in.fail(0, "header byte 1 puts the parameter section in block " + std::to_string(parameter_block) + "; it must be block 2 or later");
  const std::size_t parameter_offset = (parameter_block - 1) * kBlockBytes;
  in.require(parameter_offset, 4, "the parameter section header (block " + std::to_string(parameter_block) + ")");
  Processor processor;
  if (!detail::processorFromByte(bytes[parameter_offset + 3], processor))
    in.fail(parameter_offset + 3, "unknown processor type " + std::to_string(bytes[parameter_offset + 3]) + " (expected 84 Intel, 85 DEC or 86 MIPS)");
  in.setProcessor(processor);
  const Header header = readHeader(in);

  Capture capture;
  capture.source = source;
  capture.processor = processor;
  capture.parameters = detail::decodeParameterSection(in, parameter_offset);
  const ParameterSet& params = capture.parameters;

  // Points.
  const long points = header.points;
  if (const Parameter* used = params.find("POINT", "USED"); used && used->type != ParameterType::Char && !used->numbers.empty()) {
    if (used->unsigned16(0) != points)
      failAt(source, "POINT:USED is " + std::to_string(used->unsigned16(0)) + " but header word 2 says " + std::to_string(points) + " points");
  }

  // Storage and scale: the header's sign decides the storage, POINT:SCALE (if usable) the size.
  capture.storage = header.scale < 0 ? Storage::Float : Storage::Integer;
  double scale = header.scale;
  const double parameter_scale = numberOf(params, "POINT", "SCALE");
  if (std::isfinite(parameter_scale) && parameter_scale != 0.0) scale = parameter_scale;
  if (capture.storage == Storage::Integer && !(std::isfinite(scale) && scale != 0.0))
    failAt(source, "POINT:SCALE (header words 7-8) is " + std::to_string(scale) + ": integer data needs a finite non-zero scale");
  const float magnitude = std::isfinite(scale) ? static_cast<float>(std::fabs(scale)) : 0.0f;
  capture.point_scale = capture.storage == Storage::Float ? -magnitude : magnitude;

  // Units and labels.
  if (const Parameter* units = params.find("POINT", "UNITS"); units && units->type == ParameterType::Char) capture.units = units->string();
  if (capture.units.empty()) capture.units = "mm";
  capture.mm_per_unit = mmPerUnit(source, capture.units);

  // Frames: header words 4-5, or TRIAL:ACTUAL_*_FIELD when the range does not fit 16 bits.
  capture.first_frame = header.first_frame;
  capture.last_frame = header.last_frame;
  const long trial_start = trialField(params, "ACTUAL_START_FIELD"), trial_end = trialField(params, "ACTUAL_END_FIELD");
  if (trial_start >= 0 && trial_end >= trial_start && trial_end > 65535) {
    capture.first_frame = trial_start;
    capture.last_frame = trial_end;
  }
  if (capture.last_frame + 1 < capture.first_frame)
    failAt(source, "header words 4-5: the last frame (" + std::to_string(capture.last_frame) + ") comes before the first frame (" +
                       std::to_string(capture.first_frame) + ")");
  capture.max_interpolation_gap = header.max_gap;
  long frames = capture.frameCount();

  // Rate.
  capture.rate_hz = header.rate_hz;
  if (!(std::isfinite(capture.rate_hz) && capture.rate_hz > 0)) capture.rate_hz = numberOf(params, "POINT", "RATE");
  if (!(std::isfinite(capture.rate_hz) && capture.rate_hz > 0)) {
    if (frames > 0) failAt(source, "no frame rate: header words 11-12 and POINT:RATE are both missing, zero or not finite");
    capture.rate_hz = 0.0;
  }

  // Analog data: only its size matters here (it is skipped).
  const long analog_values = header.analog_values_per_frame;
  capture.analog_samples_per_frame = static_cast<int>(header.analog_samples_per_frame);
  capture.analog_channels = static_cast<int>(header.analog_samples_per_frame > 0 ? analog_values / header.analog_samples_per_frame : analog_values);
  if (const Parameter* used = params.find("ANALOG", "USED"); used && used->type != ParameterType::Char && !used->numbers.empty()) {
    const long channels = used->unsigned16(0);
    if (channels * header.analog_samples_per_frame != analog_values)
      failAt(source, "inconsistent analog layout: header word 3 says " + std::to_string(analog_values) +
                         " analog values per frame, but ANALOG:USED (" + std::to_string(channels) + ") x header word 10 (" +
                         std::to_string(header.analog_samples_per_frame) + " samples per frame) is " +
                         std::to_string(channels * header.analog_samples_per_frame));
    capture.analog_channels = static_cast<int>(channels);
  }

  // Data section: header word 9, else POINT:DATA_START; every byte must be in the file.
  long data_block = header.data_block;
  if (data_block < 1) data_block = params.find("POINT", "DATA_START") ? params.find("POINT", "DATA_START")->unsigned16(0) : -1;
  if (data_block < 1) failAt(source, "header word 9 (start of the data section) is 0 and POINT:DATA_START does not say either");
  DataLayout layout;
  layout.offset = static_cast<std::size_t>(data_block - 1) * kBlockBytes;
  const std::size_t word_bytes = capture.storage == Storage::Float ? 4 : 2;
  layout.frame_bytes = (static_cast<std::size_t>(points) * 4 + static_cast<std::size_t>(analog_values)) * word_bytes;
  std::size_t needed = static_cast<std::size_t>(frames) * layout.frame_bytes;
  // An exporter quirk (an Optotrak export that ezc3d reads): the header's frame range says more
  // frames than POINT:FRAMES, and the data section holds exactly POINT:FRAMES complete frames
  // (padding shorter than a frame may follow). Then POINT:FRAMES is right, with a warning naming
  // both; any other disagreement stays the error below.
  if (layout.offset <= bytes.size() && needed > bytes.size() - layout.offset && layout.frame_bytes > 0) {
    const double point_frames = numberOf(params, "POINT", "FRAMES");
    const std::size_t available = bytes.size() - layout.offset;
    if (std::isfinite(point_frames) && point_frames >= 1 && point_frames < static_cast<double>(frames) && point_frames == std::floor(point_frames)) {
      const std::size_t data_bytes = static_cast<std::size_t>(point_frames) * layout.frame_bytes;
      if (available / layout.frame_bytes == static_cast<std::size_t>(point_frames)) {
        capture.warnings.push_back("the header's frame range " + std::to_string(capture.first_frame) + "-" + std::to_string(capture.last_frame) +
                                   " (" + std::to_string(frames) + " frames) disagrees with POINT:FRAMES (" +
                                   std::to_string(static_cast<long>(point_frames)) + "), which the data section holds: read " +
                                   std::to_string(static_cast<long>(point_frames)) + " frames");
        frames = static_cast<long>(point_frames);
        capture.last_frame = capture.first_frame + frames - 1;
        needed = data_bytes;
      }
    }
  }
  if (layout.offset > bytes.size() || needed > bytes.size() - layout.offset) {
    const std::size_t available = layout.offset > bytes.size() ? 0 : bytes.size() - layout.offset;
    in.fail(std::min(layout.offset, bytes.size()),
            "truncated data section: " + std::to_string(frames) + " frames x " + std::to_string(layout.frame_bytes) +
                " bytes (" + std::to_string(points) + " points, " + std::to_string(analog_values) + " analog values, " +
                toString(capture.storage) + ") need " + std::to_string(needed) + " bytes from byte " + std::to_string(layout.offset) +
                " (block " + std::to_string(data_block) + "), but the file has " + std::to_string(available) + " (" +
                std::to_string(layout.frame_bytes ? available / layout.frame_bytes : 0) + " complete frames)");
  }

  // Labels: POINT:LABELS, LABELS2, … (often more entries than POINT:USED; the rest are unused).
  std::vector<std::string> stored = continuedStrings(params, "POINT", "LABELS");
  capture.labels.reserve(static_cast<std::size_t>(points));
  for (long p = 0; p < points; ++p)
    capture.labels.push_back(static_cast<std::size_t>(p) < stored.size() ? std::move(stored[static_cast<std::size_t>(p)]) : "POINT" + std::to_string(p + 1));

  // Sizes are now known to fit in the file: allocate and decode.
  capture.samples.resize(static_cast<std::size_t>(frames) * static_cast<std::size_t>(points));
  const double scale_mm = std::fabs(static_cast<double>(capture.point_scale)) * capture.mm_per_unit;
  switch (processor) {
    case Processor::Intel: decodeFramesFor<Processor::Intel>(capture.storage, in, layout, scale_mm, capture.mm_per_unit, capture); break;
    case Processor::Dec: decodeFramesFor<Processor::Dec>(capture.storage, in, layout, scale_mm, capture.mm_per_unit, capture); break;
    case Processor::Mips: decodeFramesFor<Processor::Mips>(capture.storage, in, layout, scale_mm, capture.mm_per_unit, capture); break;
  }
  return capture;
}

Capture parseC3d(std::string_view bytes, const std::string& source) {
  return parseC3d(std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()), source);
}

Capture readC3d(const std::filesystem::path& path) {
  const std::string bytes = readWholeFile(path);
  return parseC3d(std::string_view(bytes), path.string());
}

}  // namespace mmmsim::c3d

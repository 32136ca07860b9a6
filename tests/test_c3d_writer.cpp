// The C3D writer: every shared file re-written in 3 processor types x integer/float reads back
// equal; byte-level encodings; LABELS2; frame numbers beyond 16 bits; analog skipping; atomic writes.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/core/error.hpp"

using namespace mmmsim::c3d;
namespace fs = std::filesystem;

namespace {
const std::string kDir = MMMSIM_SHARED_DIR "/data/external/c3d/";
const std::vector<std::string> kFiles = {"ezc3d_Vicon.c3d", "cmu_01_01.c3d", "btk_PiG_Motion-FlatFoot-Full.c3d",
                                         "c3dorg_sample01_Eb015pi.c3d", "c3dorg_sample01_Eb015pr.c3d", "c3dorg_sample01_Eb015vi.c3d"};
const Processor kProcessors[] = {Processor::Intel, Processor::Dec, Processor::Mips};
const Storage kStorages[] = {Storage::Integer, Storage::Float};

// Parameters the writer sets itself (compared separately).
bool writerOwned(const Parameter& p) {
  const std::string key = p.group + ":" + p.name;
  for (const char* k : {"POINT:USED", "POINT:SCALE", "POINT:RATE", "POINT:FRAMES", "POINT:DATA_START", "POINT:UNITS", "ANALOG:USED"})
    if (equalsIgnoreCase(key, k)) return true;
  return false;
}

/// Same frames, labels, seen flags and camera masks; positions within `tolerance_mm`; residual
/// words equal when the scale is, else residuals (mm) within half the new residual step.
void expectSameCapture(const Capture& a, const Capture& b, double tolerance_mm, const std::string& what) {
  SCOPED_TRACE(what);
  EXPECT_DOUBLE_EQ(a.rate_hz, b.rate_hz);
  EXPECT_EQ(a.first_frame, b.first_frame);
  EXPECT_EQ(a.last_frame, b.last_frame);
  ASSERT_EQ(a.labels, b.labels);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  const bool same_scale = std::fabs(a.point_scale) * a.mm_per_unit == std::fabs(b.point_scale) * b.mm_per_unit;
  const double residual_step = std::fabs(b.point_scale) * b.mm_per_unit;
  double worst = 0;
  for (std::size_t i = 0; i < a.samples.size(); ++i) {
    ASSERT_EQ(a.samples[i].seen(), b.samples[i].seen()) << "sample " << i;
    if (same_scale) {
      ASSERT_EQ(a.samples[i].residual_word, b.samples[i].residual_word) << "sample " << i;
    } else if (a.samples[i].seen()) {
      ASSERT_EQ(a.samples[i].cameraMask(), b.samples[i].cameraMask()) << "sample " << i;
      const double ra = a.residualMm(a.samples[i]), rb = b.residualMm(b.samples[i]);
      if (ra <= 255 * residual_step) {
        ASSERT_NEAR(ra, rb, std::max(0.5 * residual_step, ra > 0 ? residual_step : 0.0) + 1e-9) << "sample " << i;
      }
    }
    if (!a.samples[i].seen()) continue;
    worst = std::max(worst, static_cast<double>((a.samples[i].p_lab_mm - b.samples[i].p_lab_mm).cwiseAbs().maxCoeff()));
  }
  EXPECT_LE(worst, tolerance_mm);
}
}  // namespace

TEST(C3dWriter, EveryFileRoundTripsInEveryEncoding) {
  for (const std::string& file : kFiles) {
    const Capture original = readC3d(kDir + file);
    for (Processor processor : kProcessors) {
      for (Storage storage : kStorages) {
        const std::string name = file + " as " + toString(processor) + " " + toString(storage);
        const std::string bytes = encodeC3d(original, {processor, storage});
        const Capture back = parseC3d(std::string_view(bytes), name);
        EXPECT_EQ(back.processor, processor) << name;
        EXPECT_EQ(back.storage, storage) << name;
        EXPECT_EQ(back.analog_channels, 0) << name;
        // Float targets are exact; integer targets are within half a quantisation step.
        const double step = std::fabs(static_cast<double>(back.point_scale));
        double tolerance = storage == Storage::Float ? 0.0 : 0.5 * step * (1 + 1e-6);
        if (storage == Storage::Integer) {
          double max_abs = 0;
          for (const auto& s : original.samples)
            if (s.seen()) max_abs = std::max(max_abs, static_cast<double>(s.p_lab_mm.cwiseAbs().maxCoeff()));
          tolerance += max_abs * 1.2e-7;  // float rounding of the decoded value
        }
        expectSameCapture(original, back, tolerance, name);
        // Every other parameter survives with its type, dimensions and values.
        for (const Parameter& p : original.parameters.parameters()) {
          if (writerOwned(p)) continue;
          const Parameter* q = back.parameters.find(p.group, p.name);
          ASSERT_NE(q, nullptr) << name << ": " << p.group << ":" << p.name;
          EXPECT_EQ(q->type, p.type) << p.name;
          EXPECT_EQ(q->dims, p.dims) << p.name;
          EXPECT_EQ(q->chars, p.chars) << p.name;
          EXPECT_EQ(q->numbers, p.numbers) << name << ": " << p.group << ":" << p.name;
          EXPECT_EQ(q->description, p.description) << p.name;
          EXPECT_EQ(q->locked, p.locked) << p.name;
        }
        // Re-encoding what was read is byte-identical (the writer is deterministic).
        EXPECT_EQ(encodeC3d(back, {processor, storage, std::fabs(back.point_scale)}), bytes) << name;
      }
    }
  }
}

TEST(C3dWriter, IntegerTargetKeepsTheSourceScaleWhenItFits) {
  const Capture pr = readC3d(kDir + "c3dorg_sample01_Eb015pr.c3d");
  const Capture back = parseC3d(std::string_view(encodeC3d(pr, {Processor::Mips, Storage::Integer})), "mips-int");
  EXPECT_FLOAT_EQ(back.point_scale, 0.0833333358f);
  // Same integers as the c3d.org integer encoding of the same capture.
  const Capture pi = readC3d(kDir + "c3dorg_sample01_Eb015pi.c3d");
  for (std::size_t i = 0; i < pi.samples.size(); ++i) {
    if (!pi.samples[i].seen()) continue;
    ASSERT_EQ(pi.samples[i].p_lab_mm, back.samples[i].p_lab_mm) << i;
  }
  // A scale too small for the data is refused; an explicit one that fits is used.
  EXPECT_THROW(encodeC3d(pr, {Processor::Intel, Storage::Integer, 0.001}), mmmsim::UsageError);
  const Capture coarse = parseC3d(std::string_view(encodeC3d(pr, {Processor::Intel, Storage::Integer, 0.5})), "coarse");
  EXPECT_FLOAT_EQ(coarse.point_scale, 0.5f);
}

TEST(C3dWriter, ByteLevelEncodings) {
  Capture c = readC3d(kDir + "c3dorg_sample01_Eb015pi.c3d");
  auto bytesOf = [&](Processor p, Storage s) { return encodeC3d(c, {p, s}); };
  const std::string dec = bytesOf(Processor::Dec, Storage::Integer);
  // Header as in the c3d.org DEC file: 26 points, rate 50.0 as VAX F (48 43 00 00), scale (aa 3e ab aa).
  EXPECT_EQ(dec[0], 2);
  EXPECT_EQ(dec[1], 0x50);
  EXPECT_EQ(dec.substr(2, 2), std::string("\x1a\x00", 2));
  EXPECT_EQ(dec.substr(20, 4), std::string("\x48\x43\x00\x00", 4));
  EXPECT_EQ(dec.substr(12, 4), std::string("\xaa\x3e\xab\xaa", 4));
  EXPECT_EQ(static_cast<unsigned char>(dec[512 + 3]), 85);
  const std::string mips = bytesOf(Processor::Mips, Storage::Float);
  EXPECT_EQ(static_cast<unsigned char>(mips[512 + 3]), 86);
  EXPECT_EQ(mips.substr(2, 2), std::string("\x00\x1a", 2));               // big-endian word 2
  EXPECT_EQ(mips.substr(20, 4), std::string("\x42\x48\x00\x00", 4));       // 50.0f big-endian
  const std::string intel = bytesOf(Processor::Intel, Storage::Float);
  EXPECT_EQ(intel.substr(20, 4), std::string("\x00\x00\x48\x42", 4));
  EXPECT_EQ(intel.size() % 512, 0u);
  // Float storage is twice the integer data.
  const std::size_t data_int = bytesOf(Processor::Intel, Storage::Integer).size(), data_float = intel.size();
  EXPECT_GT(data_float, data_int + 450 * 26 * 8 - 512);
}

TEST(C3dWriter, ManyPointsUseLabels2) {
  Capture c;
  c.rate_hz = 200;
  c.first_frame = 7;
  c.last_frame = 9;
  for (int p = 0; p < 300; ++p) c.labels.push_back("Subj:M" + std::to_string(p));
  c.samples.resize(3 * 300);
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    c.samples[i].p_lab_mm = Eigen::Vector3f(static_cast<float>(i), -static_cast<float>(i) * 0.5f, 1000.0f);
    c.samples[i].residual_word = static_cast<std::int16_t>(i % 3 == 0 ? -1 : static_cast<int>(i));
  }
  for (Processor processor : kProcessors) {
    for (Storage storage : kStorages) {
      const Capture back = parseC3d(std::string_view(encodeC3d(c, {processor, storage})), "many");
      ASSERT_NE(back.parameters.find("POINT:LABELS2"), nullptr);
      EXPECT_EQ(back.parameters.find("POINT:LABELS")->strings().size(), 255u);
      EXPECT_EQ(back.parameters.find("POINT:LABELS2")->strings().size(), 45u);
      EXPECT_EQ(back.parameters.find("POINT:USED")->unsigned16(), 300);
      expectSameCapture(c, back, storage == Storage::Float ? 0.0 : 0.5 * back.point_scale + 1e-3, "many");
      EXPECT_EQ(selectSubject(back, "Subj").labels[299], "M299");
    }
  }
}

TEST(C3dWriter, FrameNumbersBeyond16BitsUseTrialFields) {
  Capture c;
  c.rate_hz = 1000;
  c.first_frame = 65000;
  c.last_frame = 70999;
  c.labels = {"A"};
  c.samples.resize(6000);
  for (std::size_t i = 0; i < c.samples.size(); ++i) {
    c.samples[i].p_lab_mm = Eigen::Vector3f(1, 2, static_cast<float>(i));
    c.samples[i].residual_word = 0;
  }
  const Capture back = parseC3d(std::string_view(encodeC3d(c, {Processor::Mips, Storage::Integer})), "long");
  EXPECT_EQ(back.first_frame, 65000);
  EXPECT_EQ(back.last_frame, 70999);
  EXPECT_EQ(back.parameters.find("TRIAL:ACTUAL_END_FIELD")->unsigned16(1), 1);
  expectSameCapture(c, back, 0.5 * back.point_scale + 1e-3, "long");
}

TEST(C3dWriter, AnalogChannelsAreWrittenAndSkipped) {
  const Capture pr = readC3d(kDir + "c3dorg_sample01_Eb015pr.c3d");
  for (Processor processor : kProcessors) {
    for (Storage storage : kStorages) {
      const std::string bytes = encodeC3d(pr, {processor, storage, 0.0, 7, 5});
      const Capture back = parseC3d(std::string_view(bytes), "analog");
      EXPECT_EQ(back.analog_channels, 7);
      EXPECT_EQ(back.analog_samples_per_frame, 5);
      EXPECT_DOUBLE_EQ(back.parameters.find("ANALOG:RATE")->number(), 250.0);
      EXPECT_EQ(back.parameters.find("ANALOG:LABELS")->strings().size(), 32u);  // the stored 32 are kept
      expectSameCapture(pr, back, storage == Storage::Float ? 0.0 : 0.5 * back.point_scale + 1e-4, "analog");
    }
  }
  const Capture cmu = readC3d(kDir + "cmu_01_01.c3d");
  const Capture labelled = parseC3d(std::string_view(encodeC3d(cmu, {Processor::Mips, Storage::Float, 0.0, 7, 5})), "cmu-analog");
  EXPECT_EQ(labelled.parameters.find("ANALOG:LABELS")->strings().size(), 7u);  // cmu stores none: A1..A7
  EXPECT_EQ(labelled.analog_channels, 7);
  // The cmu edge case survives: no analog data, yet ANALOG:RATE 600.
  const Capture plain = parseC3d(std::string_view(encodeC3d(cmu)), "plain");
  EXPECT_EQ(plain.analog_channels, 0);
  EXPECT_DOUBLE_EQ(plain.parameters.find("ANALOG:RATE")->number(), 600.0);
}

TEST(C3dWriter, SubjectSelectionRewritesLabels) {
  const Capture vicon = readC3d(kDir + "ezc3d_Vicon.c3d");
  const Capture d = selectSubject(vicon, "Daphnee");
  const Capture back = parseC3d(std::string_view(encodeC3d(d, {Processor::Dec, Storage::Float})), "daphnee");
  EXPECT_EQ(back.labels, d.labels);
  EXPECT_EQ(back.parameters.find("POINT:LABELS")->strings().size(), 43u);
}

TEST(C3dWriter, WritesAtomicallyAndRefusesUnstorableValues) {
  const fs::path dir = fs::temp_directory_path() / "mmmsim_c3d_writer_test";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const Capture pi = readC3d(kDir + "c3dorg_sample01_Eb015pi.c3d");
  const fs::path out = dir / "out.c3d";
  writeC3d(out, pi, {Processor::Mips, Storage::Integer});
  const Capture back = readC3d(out);
  expectSameCapture(pi, back, 0.0, "file");
  // A seen NaN cannot be stored: nothing is written and the old file stays.
  Capture bad = pi;
  bad.samples[3].p_lab_mm.x() = std::nanf("");
  bad.samples[3].residual_word = 5;
  EXPECT_THROW(writeC3d(out, bad), mmmsim::UsageError);
  EXPECT_THROW(writeC3d(dir / "new.c3d", bad), mmmsim::UsageError);
  EXPECT_FALSE(fs::exists(dir / "new.c3d"));
  expectSameCapture(pi, readC3d(out), 0.0, "unchanged");
  std::size_t files = 0;
  for ([[maybe_unused]] const auto& entry : fs::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1u);  // no temporary left behind
  // A value too large for a VAX F-float.
  Capture huge = pi;
  huge.samples[0].p_lab_mm.x() = 3e38f;
  EXPECT_THROW(encodeC3d(huge, {Processor::Dec, Storage::Float}), mmmsim::UsageError);
  EXPECT_NO_THROW(encodeC3d(huge, {Processor::Intel, Storage::Float}));
  // Inconsistent sample count.
  Capture short_capture = pi;
  short_capture.samples.pop_back();
  EXPECT_THROW(encodeC3d(short_capture), mmmsim::UsageError);
  fs::remove_all(dir);
}

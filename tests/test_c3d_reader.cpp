// The C3D reader on the real captures in shared/data/external/c3d (facts from SOURCES.md), on
// hand-damaged files, and on deterministic mutations (a fuzz replay under the normal build).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <new>
#include <random>
#include <sstream>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/core/error.hpp"

// Largest single allocation while `g_track` is set: the bounded-allocation check below. Not
// under AddressSanitizer, which owns operator new (and has its own allocation limits).
namespace {
std::atomic<bool> g_track{false};
std::atomic<std::size_t> g_largest{0};
}  // namespace
#if !defined(__SANITIZE_ADDRESS__)
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t n) {
  if (g_track.load(std::memory_order_relaxed) && n > g_largest.load(std::memory_order_relaxed)) g_largest = n;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  try {
    return operator new(n);
  } catch (...) {
    return nullptr;
  }
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
#endif

using namespace mmmsim::c3d;

namespace {
const std::string kDir = MMMSIM_SHARED_DIR "/data/external/c3d/";

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

struct Expected {
  std::string file;
  Processor processor;
  Storage storage;
  float scale;
  double rate_hz;
  long first, last;
  int points, analog_channels, analog_samples;
  std::size_t unseen;
  std::string first_label;
  Eigen::Vector3d first_xyz;
  std::string last_label;
};

// SOURCES.md, c3d/ section.
const std::vector<Expected> kExpected = {
    {"ezc3d_Vicon.c3d", Processor::Intel, Storage::Float, -0.01f, 100, 1, 580, 51, 38, 20, 305, "boite:gauche_ext", {44.163, -276.862, 675.697}, "Daphnee:LATH"},
    {"cmu_01_01.c3d", Processor::Intel, Storage::Float, -0.05f, 120, 40, 2790, 42, 0, 1, 2773, "LBWT", {-1071.985, 587.951, 1037.334}, "RBAC-1"},
    {"btk_PiG_Motion-FlatFoot-Full.c3d", Processor::Intel, Storage::Float, -0.1f, 100, 148, 462, 193, 38, 10, 6048, "RFHD", {-1798.688, 228.038, 1436.975}, "RWristMoment"},
    {"c3dorg_sample01_Eb015pi.c3d", Processor::Intel, Storage::Integer, 0.08333f, 50, 1, 450, 26, 16, 4, 226, "RFT1", {248.583, 226.833, 37.417}, "pv4"},
    {"c3dorg_sample01_Eb015pr.c3d", Processor::Intel, Storage::Float, -0.08333f, 50, 1, 450, 26, 16, 4, 226, "RFT1", {248.583, 226.833, 37.417}, "pv4"},
    {"c3dorg_sample01_Eb015vi.c3d", Processor::Dec, Storage::Integer, 0.08333f, 50, 1, 450, 26, 16, 4, 226, "RFT1", {248.583, 226.833, 37.417}, "pv4"},
};

void expectInputError(const std::string& bytes, const std::string& name, const std::string& fragment) {
  try {
    (void)parseC3d(std::string_view(bytes), name);
    ADD_FAILURE() << name << ": parsed, expected an InputError containing '" << fragment << "'";
  } catch (const mmmsim::InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(what.rfind(name + ":", 0), 0u) << what;
    EXPECT_NE(what.find(fragment), std::string::npos) << what;
  }
}

void put16le(std::string& bytes, std::size_t at, int v) {
  bytes[at] = static_cast<char>(v & 0xff);
  bytes[at + 1] = static_cast<char>((v >> 8) & 0xff);
}
int get16le(const std::string& bytes, std::size_t at) {
  return static_cast<std::int16_t>(static_cast<std::uint8_t>(bytes[at]) | static_cast<std::uint8_t>(bytes[at + 1]) << 8);
}

/// Entry starts of an Intel parameter section, found by walking the pointers.
std::vector<std::size_t> entryStarts(const std::string& bytes) {
  std::vector<std::size_t> out;
  std::size_t pos = (static_cast<std::uint8_t>(bytes[0]) - 1) * 512 + 4;
  while (bytes[pos] != 0) {
    out.push_back(pos);
    const std::size_t length = static_cast<std::size_t>(std::abs(static_cast<int>(static_cast<std::int8_t>(bytes[pos]))));
    const int pointer = get16le(bytes, pos + 2 + length);
    if (pointer == 0) break;
    pos += 2 + length + static_cast<std::size_t>(pointer);
  }
  return out;
}
}  // namespace

TEST(C3dReader, EveryFileMatchesSources) {
  for (const Expected& e : kExpected) {
    SCOPED_TRACE(e.file);
    const Capture c = readC3d(kDir + e.file);
    EXPECT_EQ(c.source, kDir + e.file);
    EXPECT_EQ(c.processor, e.processor);
    EXPECT_EQ(c.storage, e.storage);
    EXPECT_NEAR(c.point_scale, e.scale, 1e-5);
    EXPECT_DOUBLE_EQ(c.rate_hz, e.rate_hz);
    EXPECT_EQ(c.first_frame, e.first);
    EXPECT_EQ(c.last_frame, e.last);
    EXPECT_EQ(c.frameCount(), e.last - e.first + 1);
    EXPECT_EQ(c.pointCount(), e.points);
    EXPECT_EQ(c.analog_channels, e.analog_channels);
    EXPECT_EQ(c.analog_samples_per_frame, e.analog_samples);
    EXPECT_EQ(c.samples.size(), static_cast<std::size_t>(c.frameCount()) * static_cast<std::size_t>(e.points));
    EXPECT_EQ(c.unseenCount(), e.unseen);
    EXPECT_EQ(c.units, "mm");
    ASSERT_FALSE(c.labels.empty());
    EXPECT_EQ(c.labels.front(), e.first_label);
    EXPECT_EQ(c.labels.back(), e.last_label);
    const auto p = c.positionMm(0, 0);
    ASSERT_TRUE(p.has_value());
    EXPECT_NEAR((*p - e.first_xyz).cwiseAbs().maxCoeff(), 0.0, 6e-4);
    // POINT:FRAMES and TRIAL agree with the header.
    EXPECT_EQ(c.parameters.find("POINT:FRAMES")->unsigned16(), c.frameCount());
    if (const Parameter* t = c.parameters.find("TRIAL:ACTUAL_START_FIELD")) {
      EXPECT_EQ(t->unsigned16(0), e.first);
    }
  }
}

TEST(C3dReader, FullLabelListsMatchSources) {
  const std::vector<std::string> cmu = {"LBWT", "RBWT", "LFWT", "LTHI", "RFRM", "RTHI", "RWRB", "RWRA", "STRN", "T10", "RFIN", "RUPA", "LKNE", "RKNE",
                                        "LUPA", "CLAV", "LELB", "RSHO", "LFRM", "LSHN", "RSHN", "LBHD", "LFHD", "RBHD", "RFHD", "RANK", "LANK", "RHEE",
                                        "LHEE", "LTOE", "RTOE", "LMT5", "RMT5", "RFWT", "RELB", "RBAC", "LSHO", "C7", "LWRA", "LFIN", "LWRB", "RBAC-1"};
  EXPECT_EQ(readC3d(kDir + "cmu_01_01.c3d").labels, cmu);
  const std::vector<std::string> sample01 = {"RFT1", "RFT2", "RFT3", "LFT1", "LFT2", "LFT3", "RSK1", "RSK2", "RSK3", "RSK4", "LSK1", "LSK2", "LSK3",
                                             "LSK4", "RTH1", "RTH2", "RTH3", "RTH4", "LTH1", "LTH2", "LTH3", "LTH4", "PV1",  "PV2",  "PV3",  "pv4"};
  for (const char* f : {"c3dorg_sample01_Eb015pi.c3d", "c3dorg_sample01_Eb015pr.c3d", "c3dorg_sample01_Eb015vi.c3d"})
    EXPECT_EQ(readC3d(kDir + f).labels, sample01) << f;
  const Capture vicon = readC3d(kDir + "ezc3d_Vicon.c3d");
  EXPECT_EQ(vicon.labels[7], "boite:arriere_gauche");
  EXPECT_EQ(vicon.labels[8], "Daphnee:ASISr");
  const Capture pig = readC3d(kDir + "btk_PiG_Motion-FlatFoot-Full.c3d");
  EXPECT_EQ(pig.labels[33], "RTOE");
  EXPECT_EQ(pig.labels[110], "LFHD");
  EXPECT_EQ(pig.labels[111], "CentreOfMass");
}

TEST(C3dReader, Sample01EncodingsDecodeToTheSameValues) {
  const Capture pi = readC3d(kDir + "c3dorg_sample01_Eb015pi.c3d");
  const Capture pr = readC3d(kDir + "c3dorg_sample01_Eb015pr.c3d");
  const Capture vi = readC3d(kDir + "c3dorg_sample01_Eb015vi.c3d");
  // Intel and DEC integer files: bit-identical samples (the VAX scale decodes to the IEEE one).
  EXPECT_EQ(pi.point_scale, vi.point_scale);
  ASSERT_EQ(pi.samples.size(), vi.samples.size());
  ASSERT_EQ(pi.samples.size(), pr.samples.size());
  std::size_t seen = 0;
  double worst_float_vs_int = 0;
  for (std::size_t i = 0; i < pi.samples.size(); ++i) {
    ASSERT_EQ(pi.samples[i].residual_word, vi.samples[i].residual_word) << i;
    ASSERT_EQ(pi.samples[i].residual_word, pr.samples[i].residual_word) << i;
    if (!pi.samples[i].seen()) continue;
    ++seen;
    ASSERT_EQ(pi.samples[i].p_lab_mm, vi.samples[i].p_lab_mm) << i;
    worst_float_vs_int = std::max(worst_float_vs_int, static_cast<double>((pi.samples[i].p_lab_mm - pr.samples[i].p_lab_mm).cwiseAbs().maxCoeff()));
  }
  EXPECT_EQ(seen, 11700u - 226u);
  EXPECT_LE(worst_float_vs_int, 0.5 * 0.08334);  // within the integer quantisation
  // Frame 1, RFT1..RFT3 (SOURCES.md cross-check) and their residual words.
  const std::vector<Eigen::Vector3d> xyz = {{248.583, 226.833, 37.417}, {212.667, 218.333, 88.917}, {243.583, 160.417, 38.083}};
  const std::vector<int> words = {15888, 16153, 13845};
  for (const Capture* c : {&pi, &pr, &vi}) {
    for (int p = 0; p < 3; ++p) {
      EXPECT_NEAR((*c->positionMm(0, p) - xyz[p]).cwiseAbs().maxCoeff(), 0.0, 6e-4) << c->source << " " << c->labels[p];
      EXPECT_EQ(c->sample(0, p).residual_word, words[p]) << c->source;
    }
    // 15888 = 0x3E10: cameras 2..6, residual 16 * 0.08333 mm (the c3d.org example).
    EXPECT_EQ(c->sample(0, 0).cameraMask(), 0x3e);
    EXPECT_NEAR(c->residualMm(c->sample(0, 0)), 16 * 0.0833333, 1e-5);
  }
}

TEST(C3dReader, LabelsLongerThanUsedAndParameterAccess) {
  const Capture c = readC3d(kDir + "c3dorg_sample01_Eb015vi.c3d");
  const Parameter* labels = c.parameters.find("point:labels");  // case-insensitive
  ASSERT_NE(labels, nullptr);
  EXPECT_EQ(labels->strings().size(), 48u);
  EXPECT_EQ(c.pointCount(), 26);
  EXPECT_EQ(labels->dims, (std::vector<int>{4, 48}));
  EXPECT_DOUBLE_EQ(c.parameters.find("ANALOG:RATE")->number(), 200.0);  // a DEC float parameter
  EXPECT_EQ(c.parameters.find("ANALOG:USED")->number(), 16);
  EXPECT_EQ(c.parameters.find("POINT", "NOPE"), nullptr);
  EXPECT_EQ(c.parameters.find("no colon"), nullptr);
  EXPECT_EQ(continuedStrings(c.parameters, "ANALOG", "LABELS").size(), 32u);
  // cmu_01_01: ANALOG:USED 0 while ANALOG:RATE is 600 and header word 10 is 1; no analog is skipped.
  const Capture cmu = readC3d(kDir + "cmu_01_01.c3d");
  EXPECT_EQ(cmu.parameters.find("ANALOG:USED")->number(), 0);
  EXPECT_DOUBLE_EQ(cmu.parameters.find("ANALOG:RATE")->number(), 600.0);
  EXPECT_EQ(cmu.analog_channels, 0);
  EXPECT_EQ(cmu.analog_samples_per_frame, 1);
  EXPECT_EQ(cmu.parameters.find("SUBJECTS:NAMES")->string(), "JustinFriday");
  ASSERT_TRUE(cmu.frameIndex(40).has_value());
  EXPECT_EQ(*cmu.frameIndex(40), 0);
  EXPECT_EQ(*cmu.frameIndex(2790), 2750);
  EXPECT_FALSE(cmu.frameIndex(39).has_value());
  EXPECT_FALSE(cmu.frameIndex(2791).has_value());
  EXPECT_EQ(cmu.pointIndex("RBAC-1"), 41);
  EXPECT_EQ(cmu.pointIndex("nope"), -1);
}

TEST(C3dReader, UnseenSamplesHaveNoPosition) {
  const Capture c = readC3d(kDir + "cmu_01_01.c3d");
  std::size_t checked = 0;
  for (long f = 0; f < c.frameCount() && checked < 50; ++f)
    for (int p = 0; p < c.pointCount(); ++p)
      if (!c.sample(f, p).seen()) {
        EXPECT_FALSE(c.positionMm(f, p).has_value());
        EXPECT_LT(c.residualMm(c.sample(f, p)), 0);
        EXPECT_EQ(c.sample(f, p).cameraMask(), 0);
        ++checked;
      }
  EXPECT_EQ(checked, 50u);
}

TEST(C3dReader, SubjectPrefixes) {
  const Capture c = readC3d(kDir + "ezc3d_Vicon.c3d");
  EXPECT_EQ(subjectPrefixes(c), (std::vector<std::string>{"boite:", "Daphnee:"}));
  EXPECT_EQ(subjectNames(c), (std::vector<std::string>{"boite", "Daphnee"}));
  const Capture d = selectSubject(c, "Daphnee");
  ASSERT_EQ(d.pointCount(), 43);
  EXPECT_EQ(d.labels.front(), "ASISr");
  EXPECT_EQ(d.labels.back(), "LATH");
  EXPECT_EQ(d.frameCount(), 580);
  EXPECT_EQ(d.sample(17, 0).p_lab_mm, c.sample(17, 8).p_lab_mm);
  const Capture b = selectSubject(c, "boite");
  EXPECT_EQ(b.pointCount(), 8);
  EXPECT_THROW(selectSubject(c, "daphnee"), mmmsim::UsageError);
  const Capture s = stripSubjectPrefixes(c);
  EXPECT_EQ(s.labels[0], "gauche_ext");
  EXPECT_EQ(s.labels[8], "ASISr");
  EXPECT_EQ(s.samples.size(), c.samples.size());
  // Without a prefix list: split at the first ':'. CMU labels have none.
  EXPECT_EQ(splitLabel("Bob:LASI").subject, "Bob");
  EXPECT_EQ(splitLabel("Bob:LASI").marker, "LASI");
  EXPECT_EQ(splitLabel("LASI").subject, "");
  EXPECT_EQ(splitLabel("A:B:C", {"A:B:"}).marker, "C");
  EXPECT_EQ(splitLabel("X:C", {"A:"}).marker, "X:C");
  const Capture cmu = readC3d(kDir + "cmu_01_01.c3d");
  EXPECT_TRUE(subjectPrefixes(cmu).empty());  // LABEL_PREFIXES is blank, USES_PREFIXES 0
  EXPECT_EQ(selectSubject(cmu, "").pointCount(), 42);
}

TEST(C3dReader, ManySubjectsSplitByTheirOwnPrefixes) {
  // 30000 subjects: the lookup by prefix length keeps this linear (a pairwise search would not be).
  Capture c;
  c.first_frame = 1;
  c.last_frame = 1;
  for (int k = 0; k < 30000; ++k) c.labels.push_back(std::string("S").append(std::to_string(k)).append(":M").append(std::to_string(k % 7)));
  c.labels.push_back("plain");
  c.samples.resize(c.labels.size());
  c.samples[29999].residual_word = 3;
  EXPECT_EQ(subjectNames(c).size(), 30001u);
  const Capture one = selectSubject(c, "S29999");
  ASSERT_EQ(one.labels, std::vector<std::string>{"M4"});
  EXPECT_EQ(one.samples[0].residual_word, 3);
  EXPECT_EQ(selectSubject(c, "").labels, std::vector<std::string>{"plain"});
  EXPECT_THROW(stripSubjectPrefixes(c), mmmsim::UsageError);  // M0..M6 repeat
}

TEST(C3dReader, ParameterSectionIsWalkedByPointersNotContiguity) {
  // Insert junk that looks like an entry after the 3rd entry and make its pointer skip it; the
  // padding at the end of the parameter section absorbs the shift.
  std::string bytes = slurp(kDir + "c3dorg_sample01_Eb015pi.c3d");
  const Capture before = parseC3d(std::string_view(bytes), "pi");
  const auto starts = entryStarts(bytes);
  ASSERT_GT(starts.size(), 10u);
  const std::size_t entry = starts[2], next = starts[3];
  const std::size_t length = static_cast<std::size_t>(std::abs(static_cast<int>(static_cast<std::int8_t>(bytes[entry]))));
  const std::size_t pointer_at = entry + 2 + length;
  const std::string junk = std::string("\x05\x01JUNKS\xff\x7f\x02\x00", 11) + std::string(21, '\xee');
  const std::size_t section_end = 10 * 512;  // the data start (block 11)
  ASSERT_EQ(bytes.substr(section_end - junk.size(), junk.size()), std::string(junk.size(), '\0'));
  bytes.insert(next, junk);
  bytes.erase(section_end, junk.size());
  put16le(bytes, pointer_at, get16le(bytes, pointer_at) + static_cast<int>(junk.size()));
  const Capture after = parseC3d(std::string_view(bytes), "pi-gap");
  EXPECT_EQ(after.labels, before.labels);
  EXPECT_EQ(after.parameters.parameters().size(), before.parameters.parameters().size());
  EXPECT_EQ(after.parameters.find("JUNK", "JUNKS"), nullptr);
  for (std::size_t i = 0; i < before.samples.size(); ++i) ASSERT_EQ(after.samples[i].p_lab_mm, before.samples[i].p_lab_mm);
}

TEST(C3dReader, TruncatedAndGarbageFilesGiveInputErrors) {
  const std::string good = slurp(kDir + "c3dorg_sample01_Eb015pi.c3d");
  expectInputError("", "empty.c3d", "512-byte header");
  expectInputError(good.substr(0, 511), "short.c3d", "byte 511");
  expectInputError(good.substr(0, 512), "header-only.c3d", "parameter section header");
  expectInputError(good.substr(0, 700), "in-params.c3d", "past the end of the file");
  expectInputError(good.substr(0, 10 * 512 + 1000), "in-data.c3d", "truncated data section");
  expectInputError(good.substr(0, 10 * 512 + 450 * 336 - 1), "last-byte.c3d", "449 complete frames");
  expectInputError(std::string(4096, '\0'), "zeros.c3d", "not a C3D file");
  std::mt19937 rng(7);
  std::string noise(4096, '\0');
  for (char& ch : noise) ch = static_cast<char>(rng());
  noise[1] = 0x50;
  noise[0] = 2;
  noise[512 + 3] = 84;
  EXPECT_THROW(parseC3d(std::string_view(noise), "noise.c3d"), mmmsim::InputError);

  auto damaged = [&](std::size_t at, char value) {
    std::string b = good;
    b[at] = value;
    return b;
  };
  expectInputError(damaged(1, 0x51), "key.c3d", "byte 1: not a C3D file");
  expectInputError(damaged(0, 1), "pblock.c3d", "block 1");
  expectInputError(damaged(512 + 3, 99), "proc.c3d", "byte 515: unknown processor type 99");
  // Group id byte -128 (found by fuzz_c3d: it once indexed past the 127 group slots).
  ASSERT_LT(static_cast<std::int8_t>(good[517]), 0) << "the first entry should be a group";
  expectInputError(damaged(517, static_cast<char>(0x80)), "gid.c3d", "byte 517: parameter entry with group id -128");
  expectInputError(damaged(517, 0), "gid0.c3d", "group id 0");
  // Header word 2 (points) no longer agrees with POINT:USED.
  {
    std::string b = good;
    put16le(b, 2, 27);
    expectInputError(b, "used.c3d", "POINT:USED is 26 but header word 2 says 27");
  }
  // Header word 3 vs ANALOG:USED x word 10.
  {
    std::string b = good;
    put16le(b, 4, 63);
    expectInputError(b, "analog.c3d", "inconsistent analog layout");
  }
  // Last frame before the first.
  {
    std::string b = good;
    put16le(b, 8, 0);
    put16le(b, 6, 5);
    expectInputError(b, "frames.c3d", "comes before the first frame");
  }
  // More frames than the data section holds.
  {
    std::string b = good;
    put16le(b, 8, 460);  // the zero padding after the data holds one more frame: 451 fit
    expectInputError(b, "more.c3d", "451 complete frames");
  }
  // A negative pointer, a pointer past the end, an unknown parameter type, too many elements:
  // on the first scalar parameter after the 5th entry.
  const auto starts = entryStarts(good);
  std::size_t e = 0, length = 0;
  for (std::size_t k = 5; k < starts.size() && e == 0; ++k) {
    const std::size_t n = static_cast<std::size_t>(std::abs(static_cast<int>(static_cast<std::int8_t>(good[starts[k]]))));
    if (static_cast<std::int8_t>(good[starts[k] + 1]) > 0 && good[starts[k] + 2 + n + 3] == 0) e = starts[k], length = n;
  }
  ASSERT_NE(e, 0u);
  {
    std::string b = good;
    put16le(b, e + 2 + length, -20);
    expectInputError(b, "negptr.c3d", "is negative");
  }
  {
    std::string b = good.substr(0, 10 * 512);  // parameters only
    put16le(b, e + 2 + length, 32000);
    expectInputError(b, "farptr.c3d", "past the end of the file (5120 bytes)");
  }
  {
    std::string b = good;
    b[e + 2 + length + 2] = 3;
    expectInputError(b, "type.c3d", "unknown data type 3");
  }
  {
    std::string b = good;
    b[e + 2 + length + 3] = 1;  // scalar -> 200 elements: no longer fits before the next entry
    b[e + 2 + length + 4] = static_cast<char>(200);
    expectInputError(b, "dims.c3d", "runs past the next entry");
  }
  EXPECT_THROW(readC3d("/nonexistent/file.c3d"), mmmsim::InputError);
}

TEST(C3dReader, ZeroScaleAndNonFiniteSeenPointsAreRejected) {
  // sample01 pi: group POINT has id 1; zero POINT:SCALE and header words 7-8.
  std::string b = slurp(kDir + "c3dorg_sample01_Eb015pi.c3d");
  bool patched = false;
  for (std::size_t e : entryStarts(b)) {
    const std::size_t length = static_cast<std::size_t>(std::abs(static_cast<int>(static_cast<std::int8_t>(b[e]))));
    if (b[e + 1] == 1 && b.substr(e + 2, length) == "SCALE") {
      const std::size_t data = e + 2 + length + 2 + 2 + static_cast<std::uint8_t>(b[e + 2 + length + 3]);
      for (int i = 0; i < 4; ++i) b[data + static_cast<std::size_t>(i)] = 0;
      patched = true;
    }
  }
  ASSERT_TRUE(patched);
  for (int i = 12; i < 16; ++i) b[static_cast<std::size_t>(i)] = 0;
  expectInputError(b, "zeroscale.c3d", "integer data needs a finite non-zero scale");
  // sample01 pr (float): frame 1, RFT1 x = NaN while its residual word says seen.
  std::string f = slurp(kDir + "c3dorg_sample01_Eb015pr.c3d");
  const std::string nan_bytes("\x00\x00\xc0\x7f", 4);
  f.replace(10 * 512, 4, nan_bytes);
  expectInputError(f, "nan.c3d", "byte 5120: frame 1, point 'RFT1': a coordinate is not finite");
}

// --- Deterministic mutation replay: the fuzz target's job under the normal build. -----------

namespace {
/// Small seeds in all six encodings (first 6 frames of sample01, a few analog channels).
std::vector<std::string> smallSeeds() {
  Capture c = readC3d(kDir + "c3dorg_sample01_Eb015pi.c3d");
  c.last_frame = c.first_frame + 5;
  c.samples.resize(6 * static_cast<std::size_t>(c.pointCount()));
  std::vector<std::string> seeds;
  for (Processor p : {Processor::Intel, Processor::Dec, Processor::Mips})
    for (Storage s : {Storage::Integer, Storage::Float}) seeds.push_back(encodeC3d(c, {p, s, 0.0, 3, 2}));
  return seeds;
}

std::string mutate(const std::string& seed, std::mt19937& rng) {
  std::string b = seed;
  const int edits = 1 + static_cast<int>(rng() % 4);
  for (int k = 0; k < edits; ++k) {
    // Mostly the header and parameter section, where the structure lives.
    const std::size_t hot = std::min<std::size_t>(b.size(), 4096);
    const std::size_t at = b.empty() ? 0 : (rng() % 4 == 0 ? rng() % b.size() : rng() % hot);
    switch (rng() % 7) {
      case 0: if (!b.empty()) b[at] = static_cast<char>(b[at] ^ (1 << (rng() % 8))); break;
      case 1: if (!b.empty()) b[at] = static_cast<char>(std::vector<int>{0, 1, 0x7f, 0x80, 0xff, 0x50, 84, 85, 86}[rng() % 9]); break;
      case 2: if (at + 1 < b.size()) { b[at] = static_cast<char>(rng()); b[at + 1] = static_cast<char>(rng()); } break;
      case 3: b.resize(rng() % (b.size() + 1)); break;
      case 4: if (at < b.size()) b.erase(at, 1 + rng() % 16); break;
      case 5: if (at <= b.size()) b.insert(at, std::string(1 + rng() % 16, static_cast<char>(rng()))); break;
      case 6: if (at + 2 <= b.size()) { const std::size_t from = rng() % (b.size() - 1); b[at] = b[from]; b[at + 1] = b[from + 1]; } break;
    }
  }
  return b;
}
}  // namespace

TEST(C3dReaderMutations, MutatedFilesParseOrThrowInputErrorWithBoundedAllocation) {
  const auto seeds = smallSeeds();
  std::mt19937 rng(20240601);
  int parsed = 0, rejected = 0, unwritable = 0;
  std::size_t worst_ratio_input = 0, worst_alloc = 0;
#if defined(__SANITIZE_ADDRESS__)
  constexpr int kPerSeed = 1500;  // Debug + ASan is ~20x slower per parse
#else
  constexpr int kPerSeed = 4000;
#endif
  for (const std::string& seed : seeds) {
    ASSERT_NO_THROW(parseC3d(std::string_view(seed), "seed"));
    for (int i = 0; i < kPerSeed; ++i) {
      const std::string input = mutate(seed, rng);
      g_largest = 0;
      g_track = true;
      try {
        const Capture c = parseC3d(std::string_view(input), "mutant");
        ++parsed;
        EXPECT_EQ(c.samples.size(), static_cast<std::size_t>(c.frameCount()) * c.labels.size());
        g_track = false;
        // What was read can be written in its own encoding and read again (as fuzz_c3d checks).
        std::string rewritten;
        try {
          rewritten = encodeC3d(c, {c.processor, c.storage});
        } catch (const mmmsim::UsageError&) {
          ++unwritable;
        }
        if (!rewritten.empty()) {
          const Capture again = parseC3d(std::string_view(rewritten), "rewritten");
          ASSERT_EQ(again.labels, c.labels) << "mutant " << i;
          ASSERT_EQ(again.samples.size(), c.samples.size()) << "mutant " << i;
        }
      } catch (const mmmsim::InputError& e) {
        if (!g_track) FAIL() << "mutant " << i << ": the rewritten capture does not read back: " << e.what();
        ++rejected;
      } catch (const std::exception& e) {
        g_track = false;
        FAIL() << "mutant " << i << " threw something other than InputError: " << e.what();
      }
      g_track = false;
      if (g_largest > worst_alloc) {
        worst_alloc = g_largest;
        worst_ratio_input = input.size();
      }
      // Largest single allocation stays a small multiple of the input (plus message strings).
      // (4 MiB: names for up to 65535 unlabelled points of a zero-frame file.)
      ASSERT_LE(g_largest.load(), 64 * input.size() + (std::size_t{1} << 22)) << "mutant " << i;
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(rejected, 100);
  RecordProperty("parsed", parsed);
  RecordProperty("rejected", rejected);
  EXPECT_LT(unwritable, parsed / 10);
  std::cout << "mutants: " << parsed << " parsed (" << unwritable << " not writable), " << rejected << " rejected; largest allocation " << worst_alloc << " bytes for a "
            << worst_ratio_input << "-byte input\n";
}

TEST(C3dReaderMutations, MutatedRealFilesParseOrThrowInputError) {
  for (const char* f : {"c3dorg_sample01_Eb015vi.c3d", "c3dorg_sample01_Eb015pr.c3d"}) {
    const std::string seed = slurp(kDir + f);
    std::mt19937 rng(99);
    int outcomes = 0;
    for (int i = 0; i < 300; ++i) {
      const std::string input = mutate(seed, rng);
      try {
        (void)parseC3d(std::string_view(input), f);
        ++outcomes;
      } catch (const mmmsim::InputError&) {
        ++outcomes;
      } catch (const std::exception& e) {
        FAIL() << f << " mutant " << i << ": " << e.what();
      }
    }
    EXPECT_EQ(outcomes, 300);
  }
}

// An Optotrak export's quirk: the header says frames 1-1149, POINT:FRAMES says 29 and the data
// section holds exactly 29 frames. Read as 29 frames with a warning naming both counts; any
// other disagreement stays an error. The file is the writer's, with header word 5 then damaged.
TEST(C3dReader, HeaderFrameRangeBeyondPointFramesAndDataReadsPointFramesWithAWarning) {
  Capture c = readC3d(kDir + "c3dorg_sample01_Eb015pi.c3d");
  c.samples.resize(static_cast<std::size_t>(29) * c.labels.size());
  c.first_frame = 1;
  c.last_frame = 29;
  std::string bytes = encodeC3d(c);  // Intel, float: header words are little-endian
  ASSERT_TRUE(parseC3d(std::string_view(bytes), "clean.c3d").warnings.empty());
  bytes[8] = static_cast<char>(1149 & 0xff);
  bytes[9] = static_cast<char>(1149 >> 8);
  const Capture read = parseC3d(std::string_view(bytes), "optotrak.c3d");
  EXPECT_EQ(read.frameCount(), 29);
  EXPECT_EQ(read.last_frame, 29);
  ASSERT_EQ(read.warnings.size(), 1u);
  EXPECT_NE(read.warnings[0].find("1-1149 (1149 frames)"), std::string::npos) << read.warnings[0];
  EXPECT_NE(read.warnings[0].find("POINT:FRAMES (29)"), std::string::npos) << read.warnings[0];
  for (long f = 0; f < 29; ++f)
    for (int p = 0; p < c.pointCount(); ++p) EXPECT_EQ(read.sample(f, p).p_lab_mm, c.sample(f, p).p_lab_mm);
  // More complete frames than POINT:FRAMES (the "more.c3d" case above), or fewer: still errors.
  expectInputError(bytes + std::string(2048, '\0'), "more.c3d", "truncated data section");
  expectInputError(bytes.substr(0, bytes.size() - 600), "less.c3d", "truncated data section");
}

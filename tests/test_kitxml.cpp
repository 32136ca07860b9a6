// KIT legacy MMM XML: reading the real KIT-ML motion, lossless write/read, the MMM mapping, and
// malformed input → InputError with file and line.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/kit_xml.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace fs = std::filesystem;
using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

const fs::path kKitFile = fs::path(MMMSIM_SHARED_DIR) / "data/external/mmm/kitml_00001_mmm.xml";

fs::path tempPath(const std::string& name) { return fs::temp_directory_path() / ("mmmsim_kitxml_" + std::to_string(::getpid()) + "_" + name); }

bool bitEqual(const FrameMatrix& a, const FrameMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() &&
         (a.size() == 0 || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

std::string errorOf(const std::string& text) {
  try {
    parseKitXml(text, "bad.xml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string tinyKit(const std::string& frames, const std::string& joints = "<Joint name='LKx_joint'/><Joint name='LFx_joint'/>") {
  return "<?xml version='1.0'?>\n<MMM>\n<Motion name='t'>\n<JointOrder>" + joints + "</JointOrder>\n<MotionFrames>\n" + frames +
         "</MotionFrames>\n</Motion>\n</MMM>\n";
}

std::string frame(double t, const std::string& joints = "0.5 0.25", const std::string& root = "1 2 3") {
  return "<MotionFrame>\n<Timestep>" + std::to_string(t) + "</Timestep>\n<RootPosition>" + root +
         "</RootPosition>\n<RootRotation>0 0 0</RootRotation>\n<JointPosition>" + joints + "</JointPosition>\n</MotionFrame>\n";
}

}  // namespace

TEST(KitXml, ReadsKitml00001WithTheFactsOfSources) {
  const KitMotion m = readKitXml(kKitFile);
  EXPECT_EQ(m.name, "subject_id_4");
  EXPECT_EQ(m.model_file, "mmm.xml");
  EXPECT_EQ(m.processor_type, "Winter");
  ASSERT_TRUE(m.height_m && m.mass_kg);
  EXPECT_EQ(*m.height_m, 1.82);
  EXPECT_EQ(*m.mass_kg, 100.0);
  EXPECT_EQ(m.jointCount(), 44);
  EXPECT_EQ(m.joint_order.front(), "BLNx_joint");
  EXPECT_EQ(m.joint_order.back(), "RMrot_joint");
  ASSERT_EQ(m.frameCount(), 378);
  EXPECT_EQ(m.timesteps_s.front(), 0.0);
  EXPECT_EQ(m.timesteps_s.back(), 3.77);
  EXPECT_EQ(m.root_position_mm(0, 0), 1142.97);
  EXPECT_EQ(m.root_position_mm(0, 1), -252.854);
  EXPECT_EQ(m.root_position_mm(0, 2), 973.526);
  EXPECT_EQ(m.root_rotation_rad(0, 0), -0.0735726);
  EXPECT_EQ(m.root_rotation_rad(0, 1), -0.0238353);
  EXPECT_EQ(m.root_rotation_rad(0, 2), 1.64312);
  EXPECT_EQ(m.joint_position_rad(0, 0), -0.612953);  // BLNx of frame 0
  EXPECT_EQ(m.joint_velocity.rows(), 378);
  EXPECT_EQ(m.joint_velocity.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_EQ(m.joint_acceleration.cwiseAbs().maxCoeff(), 0.0);
}

TEST(KitXml, AsMmmIs100HzInMillisecondsWithRootPositionInMm) {
  const KitImport in = readKitAsMmm(kKitFile);
  const Motion& m = in.motion;
  EXPECT_EQ(m.layout->name(), "mmm");
  ASSERT_EQ(m.frameCount(), 378);
  const TimingInfo t = timingOf(m);
  EXPECT_NEAR(t.rate_hz, 100.0, 1e-9);
  EXPECT_TRUE(t.regular);
  EXPECT_NEAR(m.timestamps_ms.back(), 3770.0, 1e-9);
  EXPECT_EQ(m.frames(0, 0), 1142.97);
  EXPECT_EQ(m.frames(0, 1), -252.854);
  EXPECT_EQ(m.frames(0, 2), 973.526);
  ASSERT_TRUE(in.height_m && in.mass_kg);
  EXPECT_EQ(*in.height_m, 1.82);
  EXPECT_EQ(*in.mass_kg, 100.0);
  // Joint values land by name: BLNx (KIT column 0) is VC7's α; LEz (column 16) is LE's β.
  EXPECT_EQ(m.frames(0, m.layout->componentIndex("BLNx_joint")), -0.612953);
  const KitMotion raw = readKitXml(kKitFile);
  for (int j = 0; j < raw.jointCount(); ++j) {
    const int i = m.layout->componentIndex(raw.joint_order[j]);
    if (i >= 0) {
      EXPECT_EQ(m.frames(200, i), raw.joint_position_rad(200, j)) << raw.joint_order[j];
    }
  }
}

TEST(KitXml, DroppedAndMissingJointsAreListedAndSternoclavicularIsZero) {
  const KitImport in = readKitAsMmm(kKitFile);
  EXPECT_EQ(in.dropped_joints, (std::vector<std::string>{"LFx_joint", "LMrot_joint", "RFx_joint", "RMrot_joint"}));
  EXPECT_EQ(in.missing_joints, (std::vector<std::string>{"LSCx_joint", "LSCz_joint", "LSCy_joint", "RSCx_joint", "RSCz_joint", "RSCy_joint"}));
  ASSERT_GE(in.warnings.size(), 2u);
  EXPECT_NE(in.warnings[0].find("LMrot_joint"), std::string::npos);
  EXPECT_NE(in.warnings[1].find("RSCy_joint"), std::string::npos);
  for (const char* sc : {"LSCx_joint", "LSCz_joint", "LSCy_joint", "RSCx_joint", "RSCz_joint", "RSCy_joint"})
    EXPECT_EQ(in.motion.frames.col(in.motion.layout->componentIndex(sc)).cwiseAbs().maxCoeff(), 0.0) << sc;
}

TEST(KitXml, WriteThenReadIsBitIdentical) {
  const KitMotion a = readKitXml(kKitFile);
  const fs::path out = tempPath("roundtrip.xml");
  writeKitXml(out, a);
  const KitMotion b = readKitXml(out);
  fs::remove(out);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.model_file, b.model_file);
  EXPECT_EQ(a.joint_order, b.joint_order);
  EXPECT_EQ(a.height_m, b.height_m);
  EXPECT_EQ(a.mass_kg, b.mass_kg);
  ASSERT_EQ(a.timesteps_s.size(), b.timesteps_s.size());
  EXPECT_EQ(std::memcmp(a.timesteps_s.data(), b.timesteps_s.data(), sizeof(double) * a.timesteps_s.size()), 0);
  EXPECT_TRUE(bitEqual(a.root_position_mm, b.root_position_mm));
  EXPECT_TRUE(bitEqual(a.root_rotation_rad, b.root_rotation_rad));
  EXPECT_TRUE(bitEqual(a.joint_position_rad, b.joint_position_rad));
  EXPECT_TRUE(bitEqual(a.joint_velocity, b.joint_velocity));
  EXPECT_TRUE(bitEqual(a.joint_acceleration, b.joint_acceleration));
  // And so the MMM motions made from them are bit-identical too.
  EXPECT_TRUE(bitEqual(kitToMmm(a).motion.frames, kitToMmm(b).motion.frames));
}

// Names and comments with carriage returns (alone and before LF) come back unchanged: XML turns
// raw CR and CR LF into LF, so the writer must write CR as a character reference (fuzz_kitxml).
TEST(KitXml, CarriageReturnsInNamesAndCommentsSurviveWriteThenRead) {
  KitMotion a = readKitXml(kKitFile);
  a.name = "take\r\n1\r2";
  a.comments = {"line one\r\nline two\rthree"};  // (the reader trims a comment's ends)
  const KitMotion b = parseKitXml(formatKitXml(a), "rewritten");
  EXPECT_EQ(b.name, a.name);
  EXPECT_EQ(b.comments, a.comments);
  EXPECT_EQ(parseKitXml(formatKitXml(b), "again").name, a.name);
}

TEST(KitXml, WrittenFileKeepsKitsLayout) {
  // The original's frame lines, byte for byte (numbers in KIT's files are already shortest form).
  const std::string original = readWholeFile(kKitFile);
  const std::string written = formatKitXml(readKitXml(kKitFile));
  const auto frames_at = [](const std::string& s) { return s.find("<MotionFrames>"); };
  EXPECT_EQ(written.substr(frames_at(written), 2000), original.substr(frames_at(original), 2000));
}

TEST(KitXml, MmmToKitToMmmKeepsJointsExactlyAndRootRotationToRoundOff) {
  const KitImport in = readKitAsMmm(kKitFile);
  KitExportOptions options;
  options.height_m = 1.82;
  options.mass_kg = 100;
  const fs::path out = tempPath("from_mmm.xml");
  writeMmmAsKit(out, in.motion, options);
  const KitImport back = readKitAsMmm(out);
  fs::remove(out);
  EXPECT_TRUE(back.dropped_joints.empty());
  EXPECT_TRUE(back.missing_joints.empty());  // the SC joints are written (KIT's mmm.xml has them)
  ASSERT_EQ(back.motion.frameCount(), in.motion.frameCount());
  EXPECT_EQ(*back.height_m, 1.82);
  double root_err = 0;
  for (int f = 0; f < in.motion.frameCount(); ++f) {
    EXPECT_NEAR(back.motion.timestamps_ms[f], in.motion.timestamps_ms[f], 1e-9);
    for (int i = 0; i < 52; ++i) {
      if (i >= 3 && i < 6)
        root_err = std::max(root_err, std::abs(back.motion.frames(f, i) - in.motion.frames(f, i)));
      else
        EXPECT_EQ(back.motion.frames(f, i), in.motion.frames(f, i)) << f << " " << i;
    }
  }
  EXPECT_LT(root_err, 1e-12);
}

TEST(KitXml, RejectsMalformedInputWithFileAndLine) {
  EXPECT_EQ(errorOf(""), "bad.xml: empty file (expected a KIT MMM XML document)");
  // Truncated document: tinyxml2's error line.
  const std::string good = tinyKit(frame(0) + frame(0.01));
  const std::string truncated = good.substr(0, good.size() / 2);
  EXPECT_NE(errorOf(truncated).find("bad.xml:"), std::string::npos);
  EXPECT_NE(errorOf(truncated).find("malformed XML"), std::string::npos);
  // Wrong value count: line of the <JointPosition> of the second frame (line 16).
  EXPECT_EQ(errorOf(tinyKit(frame(0) + frame(0.01, "0.5"))),
            "bad.xml:16: <JointPosition> has 1 values, expected 2 (2 joints in <JointOrder>)");
  EXPECT_EQ(errorOf(tinyKit(frame(0, "0.5 0.25 7"))), "bad.xml:10: <JointPosition> has more than the 2 values expected (2 joints in <JointOrder>)");
  EXPECT_EQ(errorOf(tinyKit(frame(0, "0.5 abc"))), "bad.xml:10: <JointPosition> value 2: expected a number, found 'abc'");
  EXPECT_EQ(errorOf(tinyKit(frame(0, "0.5 nan"))), "bad.xml:10: <JointPosition> value 2 is not finite ('nan')");
  EXPECT_EQ(errorOf(tinyKit(frame(0, "0.5 0.5", "1 2"))), "bad.xml:8: <RootPosition> has 2 values, expected 3 (x y z in mm)");
  // Unknown and repeated joints: the <JointOrder> line.
  EXPECT_EQ(errorOf(tinyKit(frame(0), "<Joint name='LKx_joint'/><Joint name='Elbow_joint'/>")),
            "bad.xml:4: unknown joint 'Elbow_joint' (not a joint of KIT's MMM reference model)");
  EXPECT_EQ(errorOf(tinyKit(frame(0), "<Joint name='LKx_joint'/><Joint name='LKx_joint'/>")),
            "bad.xml:4: joint 'LKx_joint' listed twice in <JointOrder>");
  // Time going backwards.
  EXPECT_EQ(errorOf(tinyKit(frame(0.02) + frame(0.01))),
            "bad.xml:13: timestep 0.01 s of frame 1 is not after 0.02 s (timesteps must increase)");
  EXPECT_EQ(errorOf("<?xml version='1.0'?>\n<Robot/>\n"), "bad.xml:2: expected the root element <MMM>, found <Robot>");
  EXPECT_EQ(errorOf("<MMM version='2.0'>\n</MMM>"), "bad.xml:1: MMM format version 2.0 is not supported (only the legacy format without a version)");
  EXPECT_EQ(errorOf(tinyKit("")), "bad.xml:5: <MotionFrames> holds no <MotionFrame>");
  EXPECT_NE(errorOf(tinyKit("<MotionFrame>\n<Timestep>0</Timestep>\n</MotionFrame>\n")).find("bad.xml:6: <MotionFrame> has no <RootPosition>"),
            std::string::npos);
}

TEST(KitXml, MutatedFilesEitherParseOrThrowInputError) {
  // A short deterministic mutation run over a small valid document (the libFuzzer target
  // fuzz/fuzz_kitxml.cpp does the long run).
  const std::string base = tinyKit(frame(0) + frame(0.01, "1e-3 -2") + frame(0.02));
  std::mt19937 rng(6);
  const std::string alphabet = "<>/='\" 0123456789.-+eE\n\tMotionFrameJointabc&;";
  int parsed = 0, rejected = 0;
  for (int iteration = 0; iteration < 3000; ++iteration) {
    std::string s = base;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.erase(at, 1 + rng() % 8); break;
        default: s.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
    }
    try {
      const KitMotion m = parseKitXml(s, "mutant.xml");
      EXPECT_EQ(m.joint_position_rad.rows(), m.frameCount());
      (void)kitToMmm(m);
      ++parsed;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("mutant.xml", 0), 0u) << e.what();
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(rejected, 0);
}

TEST(KitXml, WriterIsAtomicAndRefusesNonFiniteValues) {
  KitMotion m = readKitXml(kKitFile);
  const fs::path out = tempPath("atomic.xml");
  std::ofstream(out) << "previous contents";
  m.joint_position_rad(5, 3) = std::nan("");
  EXPECT_THROW(writeKitXml(out, m), InputError);
  EXPECT_EQ(readWholeFile(out), "previous contents");
  fs::remove(out);
}

// The BVH reader on the two real files (facts of SOURCES.md), its quirks (CRLF/LF/CR, leading-dot
// numbers, colons in names, several channel orders), malformed input → InputError with file and
// line, a deterministic mutation run, and the forward kinematics / unit guess.
#include <gtest/gtest.h>

#include <filesystem>
#include <random>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_fk.hpp"
#include "mmmsim/core/error.hpp"

namespace fs = std::filesystem;
using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

const fs::path kBvhDir = fs::path(MMMSIM_SHARED_DIR) / "data/external/bvh";

std::string errorOf(const std::string& text) {
  try {
    parseBvh(text, "bad.bvh");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(no error)";
}

// A two-joint file: root with 6 channels (ZXY rotation), a child with ZYX, an End Site.
const std::string kSmall =
    "HIERARCHY\n"
    "ROOT mixamorig:Hips\n"
    "{\n"
    "  OFFSET 0 0 0\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT Left Up Leg\n"
    "  {\n"
    "    OFFSET 10 -40 0\n"
    "    CHANNELS 3 Zrotation Yrotation Xrotation\n"
    "    End Site\n"
    "    {\n"
    "      OFFSET 0 -45 0\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: .0333333\n"
    "1 90 3 0 0 0 0 0 0\n"
    "1 90 3 0 90 0 0 0 -90\n";

std::string withLineEnds(std::string text, const std::string& eol) {
  std::string out;
  for (char c : text) {
    if (c == '\n')
      out += eol;
    else
      out += c;
  }
  return out;
}

}  // namespace

TEST(BvhRead, CmuFileHasTheCountsOfSources) {
  const BvhMotion m = readBvh(kBvhDir / "cmu_131_01.bvh");
  EXPECT_EQ(m.skeleton.jointCount(), 31);
  EXPECT_EQ(m.skeleton.endSiteCount(), 7);
  EXPECT_EQ(m.skeleton.channel_count, 96);
  EXPECT_EQ(m.frameCount(), 994);
  EXPECT_EQ(m.frame_time_s, 0.0083333);
  EXPECT_EQ(m.skeleton.joints[0].name, "Hips");
  EXPECT_EQ(m.skeleton.joints.back().name, "RThumb");
  // Root channels Xposition Yposition Zposition Zrotation Yrotation Xrotation; frame 1 values.
  const std::vector<BvhChannel> root{BvhChannel::Xposition, BvhChannel::Yposition, BvhChannel::Zposition,
                                     BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation};
  EXPECT_EQ(m.skeleton.joints[0].channels, root);
  const double first[6] = {5.2300, 16.9002, -33.8986, -5.4029, 9.8098, 10.4956};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(m.values(0, k), first[k]);
  // The file mixes channel orders: LeftShoulder is Z X Y, LeftHip Z Y X.
  const BvhJoint& shoulder = m.skeleton.joints[m.skeleton.find("LeftShoulder")];
  EXPECT_EQ(shoulder.channels, (std::vector<BvhChannel>{BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation}));
  const BvhJoint& hip = m.skeleton.joints[m.skeleton.find("LeftHip")];
  EXPECT_EQ(hip.channels, (std::vector<BvhChannel>{BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation}));
  EXPECT_EQ(hip.parent, m.skeleton.find("LHipJoint"));
  EXPECT_EQ(hip.offset, Eigen::Vector3d(1.24777, -1.64261, 0.71711));
}

TEST(BvhRead, ThreejsFileHasTheCountsOfSources) {
  const BvhMotion m = readBvh(kBvhDir / "threejs_pirouette.bvh");
  EXPECT_EQ(m.skeleton.jointCount(), 43);
  EXPECT_EQ(m.skeleton.endSiteCount(), 14);
  EXPECT_EQ(m.skeleton.channel_count, 132);
  EXPECT_EQ(m.frameCount(), 592);
  EXPECT_EQ(m.frame_time_s, 0.00833333);
  EXPECT_EQ(m.skeleton.joints[0].name, "hip");
  const double first[6] = {15.3137, 84.8855, 152.037, 0.0, 0.0, 0.0};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(m.values(0, k), first[k]);
  EXPECT_EQ(m.skeleton.joints[1].channels,
            (std::vector<BvhChannel>{BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation}));
}

TEST(BvhRead, UnitGuessFromTheRestHeight) {
  const BvhMotion threejs = readBvh(kBvhDir / "threejs_pirouette.bvh");
  EXPECT_NEAR(bvhRestExtent(threejs.skeleton, Axis::Y), 152.686, 1e-3);  // feet to eye End Sites, cm
  EXPECT_EQ(bvhGuessUnit(threejs.skeleton, Axis::Y), BvhUnit::Centimetre);
  // The CMU skeleton is 24.27 units tall: no common length unit gives a human height.
  const BvhMotion cmu = readBvh(kBvhDir / "cmu_131_01.bvh");
  EXPECT_NEAR(bvhRestExtent(cmu.skeleton, Axis::Y), 24.267, 1e-3);
  EXPECT_EQ(bvhGuessUnit(cmu.skeleton, Axis::Y), BvhUnit::Unknown);
  EXPECT_EQ(parseBvhUnit("cmu"), BvhUnit::CmuAsf);
  EXPECT_NEAR(bvhUnitToMm(BvhUnit::CmuAsf), 56.444, 1e-3);
  EXPECT_THROW(parseBvhUnit("furlong"), UsageError);
}

TEST(BvhRead, LineEndsNamesAndChannelOrders) {
  for (const std::string eol : {"\n", "\r\n", "\r"}) {
    const BvhMotion m = parseBvh(withLineEnds(kSmall, eol), "small.bvh");
    ASSERT_EQ(m.skeleton.jointCount(), 2);
    EXPECT_EQ(m.skeleton.joints[0].name, "mixamorig:Hips");
    EXPECT_EQ(m.skeleton.joints[1].name, "Left Up Leg");
    EXPECT_EQ(m.skeleton.joints[1].first_channel, 6);
    EXPECT_EQ(m.frame_time_s, 0.0333333);
    EXPECT_EQ(m.frameCount(), 2);
    EXPECT_EQ(m.values(1, 8), -90.0);
  }
  // An error's line number counts CRLF, LF and lone CR alike.
  const std::string bad = withLineEnds(kSmall, "\r\n").replace(withLineEnds(kSmall, "\r\n").find("OFFSET 10"), 6, "OFSET ");
  EXPECT_EQ(errorOf(bad), "bad.bvh:8:5: unknown keyword 'OFSET' in HIERARCHY");
}

TEST(BvhRead, ForwardKinematicsComposesChannelsInFileOrder) {
  const BvhMotion m = parseBvh(kSmall, "small.bvh");
  BvhPose pose;
  bvhForwardKinematics(m.skeleton, nullptr, pose);
  EXPECT_LT((pose.p_world_end_site[0] - Eigen::Vector3d(10, -85, 0)).norm(), 1e-12);
  // Frame 1: root at (1, 90, 3) turned by Xrotation 90 (channels Z X Y: Rz(0)·Rx(90)·Ry(0));
  // the child turned by Xrotation −90 (its Z Y X order: Rz(0)·Ry(0)·Rx(−90)).
  bvhForwardKinematics(m.skeleton, m.values.row(1).data(), pose);
  const Eigen::Matrix3d R_root = Rx(M_PI / 2);
  const Eigen::Vector3d p_child = Eigen::Vector3d(1, 90, 3) + R_root * Eigen::Vector3d(10, -40, 0);
  EXPECT_LT((pose.p_world_joint[1] - p_child).norm(), 1e-12);
  EXPECT_LT((pose.R_world_joint[1] - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_LT((pose.p_world_end_site[0] - (p_child + Eigen::Vector3d(0, -45, 0))).norm(), 1e-12);
  // Channel order matters: the same three angles as ZXY and as ZYX give different rotations.
  BvhJoint zxy, zyx;
  zxy.channels = {BvhChannel::Zrotation, BvhChannel::Xrotation, BvhChannel::Yrotation};
  zyx.channels = {BvhChannel::Zrotation, BvhChannel::Yrotation, BvhChannel::Xrotation};
  const double row_zxy[3] = {30, 40, 50}, row_zyx[3] = {30, 50, 40};  // the same z, x, y angles
  const double d2r = M_PI / 180;
  EXPECT_LT((bvhLocalRotation(zxy, row_zxy) - Rz(30 * d2r) * Rx(40 * d2r) * Ry(50 * d2r)).norm(), 1e-12);
  EXPECT_LT((bvhLocalRotation(zyx, row_zyx) - Rz(30 * d2r) * Ry(50 * d2r) * Rx(40 * d2r)).norm(), 1e-12);
  EXPECT_GT((bvhLocalRotation(zxy, row_zxy) - bvhLocalRotation(zyx, row_zyx)).norm(), 0.1);
}

TEST(BvhRead, MalformedFilesNameFileAndLine) {
  EXPECT_EQ(errorOf(""), "bad.bvh:1:1: empty file (expected HIERARCHY)");
  EXPECT_EQ(errorOf("HIERARCHY\nROOT a\n{\n  OFFSET 0 0 0\n"),
            "bad.bvh:5:1: unexpected end of file inside joint a (opened at line 2): the file is truncated");
  // Truncated motion: one of the two declared lines is missing.
  const std::string truncated = kSmall.substr(0, kSmall.rfind("1 90 3 0 90"));
  EXPECT_EQ(errorOf(truncated), "bad.bvh:20: the file is truncated: 'Frames: 2' declared, 1 motion lines found");
  // Wrong channel counts: a motion line short of values, one with too many, CHANNELS lying.
  std::string short_line = kSmall;
  short_line.replace(short_line.rfind(" -90"), 4, "");
  EXPECT_EQ(errorOf(short_line), "bad.bvh:20: motion line of frame 1 has 8 values, the HIERARCHY declares 9 channels");
  std::string long_line = kSmall;
  long_line.replace(long_line.rfind(" -90"), 4, " -90 7");
  EXPECT_EQ(errorOf(long_line), "bad.bvh:20: motion line of frame 1 has more than the 9 values the HIERARCHY declares");
  std::string lying = kSmall;
  lying.replace(lying.find("CHANNELS 3"), 10, "CHANNELS 4");
  EXPECT_EQ(errorOf(lying), "bad.bvh:9: CHANNELS 4 of joint Left Up Leg lists only 3 channel names");
  std::string extra = kSmall;
  extra.replace(extra.find("CHANNELS 3"), 10, "CHANNELS 2");
  EXPECT_EQ(errorOf(extra), "bad.bvh:9:36: CHANNELS 2 of joint Left Up Leg is followed by a further name 'Xrotation'");
  std::string unknown_channel = kSmall;
  unknown_channel.replace(unknown_channel.find("Zrotation Yrotation"), 9, "Wrotation");
  EXPECT_EQ(errorOf(unknown_channel), "bad.bvh:9:16: unknown channel 'Wrotation' (expected Xposition … Zrotation)");
  std::string nan = kSmall;
  nan.replace(nan.rfind("-90"), 3, "nan");
  EXPECT_EQ(errorOf(nan), "bad.bvh:20:19: non-finite value 'nan' (NaN and Inf are not allowed)");
  std::string word = kSmall;
  word.replace(word.rfind("-90"), 3, "x1");
  EXPECT_EQ(errorOf(word), "bad.bvh:20:19: expected a channel value, found 'x1'");
  EXPECT_EQ(errorOf(kSmall + "1 2 3 4 5 6 7 8 9\n"), "bad.bvh:21: more motion lines than 'Frames: 2' declares");
  std::string dup = kSmall;
  dup.replace(dup.find("Left Up Leg"), 11, "mixamorig:Hips");
  EXPECT_EQ(errorOf(dup), "bad.bvh:6:3: joint name 'mixamorig:Hips' used twice");
  std::string time = kSmall;
  time.replace(time.find(".0333333"), 8, "0");
  EXPECT_EQ(errorOf(time), "bad.bvh:18:13: frame time must be positive, found '0'");
  EXPECT_EQ(errorOf("HIERARCHY\nJOINT a\n"), "bad.bvh:2:1: expected ROOT or MOTION, found 'JOINT'");
  EXPECT_EQ(errorOf("HIERARCHY\nROOT a\n{\n}\n}\n"), "bad.bvh:5:1: expected ROOT or MOTION, found '}'");
}

TEST(BvhRead, MutatedFilesEitherParseOrThrowInputError) {
  // Short deterministic mutation run (fuzz/fuzz_bvh.cpp does the long one): every mutant either
  // parses into a consistent motion or is rejected with an InputError naming the file.
  std::mt19937 rng(131);
  const std::string alphabet = "{}\n\r\t 0123456789.-+eE:ROOTJOINTEnd SiteOFFSETCHANNELSXYZrotationposition";
  int parsed = 0, rejected = 0;
  BvhPose pose;
  for (int iteration = 0; iteration < 4000; ++iteration) {
    std::string s = kSmall;
    const int edits = 1 + static_cast<int>(rng() % 4);
    for (int e = 0; e < edits && !s.empty(); ++e) {
      const size_t at = rng() % s.size();
      switch (rng() % 3) {
        case 0: s[at] = alphabet[rng() % alphabet.size()]; break;
        case 1: s.erase(at, 1 + rng() % 6); break;
        default: s.insert(at, 1, alphabet[rng() % alphabet.size()]);
      }
    }
    try {
      const BvhMotion m = parseBvh(s, "mutant.bvh");
      EXPECT_EQ(m.values.cols(), m.skeleton.channel_count);
      for (int f = 0; f < m.frameCount(); ++f) bvhForwardKinematics(m.skeleton, m.values.row(f).data(), pose);
      ++parsed;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()).rfind("mutant.bvh", 0), 0u) << e.what();
      ++rejected;
    }
  }
  EXPECT_GT(parsed, 100);
  EXPECT_GT(rejected, 100);
}

// BVH → MMM on the two real files (forward-kinematics agreement of hands, feet and head with the
// BVH's own FK, scaled to the MMM height), MMM → BVH → MMM round trip (1e-9 rad), mapping files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <cstring>
#include <fstream>
#include <map>
#include <set>

#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_fk.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/converters/bvh_to_mmm.hpp"
#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/mmm_to_bvh.hpp"
#include "mmmsim/core/error.hpp"

namespace fs = std::filesystem;
using namespace mmmsim;
using namespace mmmsim::converters;

namespace {

const fs::path kBvhDir = fs::path(MMMSIM_SHARED_DIR) / "data/external/bvh";

void report(const std::string& what, const BvhMmmAgreement& a) {
  std::printf("%s: all points rms %.1f mm, max %.1f mm\n", what.c_str(), a.rms_mm_all, a.max_mm_all);
  for (size_t i = 0; i < a.names.size(); ++i) std::printf("  %-16s rms %6.1f  max %6.1f mm\n", a.names[i].c_str(), a.rms_mm[i], a.max_mm[i]);
}

// The BVH's rest pose held for one frame (root position kept): what the two skeletons' different
// proportions alone cost, before any motion.
BvhMotion restOnly(const BvhMotion& m) {
  BvhMotion rest = m;
  rest.values = m.values.topRows(1);
  for (const BvhJoint& j : m.skeleton.joints)
    for (size_t k = 0; k < j.channels.size(); ++k)
      if (isRotation(j.channels[k])) rest.values(0, j.first_channel + static_cast<int>(k)) = 0;
  return rest;
}

double pelvisTiltDeg(const Motion& m, int f) {
  const Eigen::Matrix3d R = composeEuler(kXZY, Eigen::Vector3d(m.frames(f, 3), m.frames(f, 4), m.frames(f, 5)));
  return std::acos(std::clamp(R(2, 2), -1.0, 1.0)) * 180.0 / M_PI;
}

// A smooth MMM motion inside the KIT joint limits, the root turning by more than a half turn.
Motion syntheticMmm(int frames) {
  const LayoutPtr& layout = mmmLayout();
  Motion m(layout, frames);
  for (int f = 0; f < frames; ++f) {
    const double t = f * 0.01;
    m.timestamps_ms[f] = f * 10.0;
    m.frames(f, 0) = 300 * std::sin(0.7 * t);
    m.frames(f, 1) = 500 * t;
    m.frames(f, 2) = 930 + 20 * std::sin(3 * t);
    for (int i = 3; i < layout->dof(); ++i) m.frames(f, i) = 0.25 * std::sin(1.3 * t + 0.37 * i);
    m.frames(f, 4) = -1.0 + 2.5 * t;  // root yaw −1 … 4 rad: through ±π/2 and π
    m.frames(f, layout->componentIndex("LEx_joint")) = 0.9 + 0.6 * std::sin(2 * t);   // elbow flexion 0.3 … 1.5
    m.frames(f, layout->componentIndex("REx_joint")) = 0.05 + 0.04 * std::sin(2 * t); // nearly straight
    m.frames(f, layout->componentIndex("LKx_joint")) = -0.8 - 0.7 * std::sin(t);      // knee −1.5 … −0.1
    m.frames(f, layout->componentIndex("RKx_joint")) = -0.3;
    m.frames(f, layout->componentIndex("LSy_joint")) = 1.2 + 0.3 * std::sin(t);       // arm raised sideways
    m.frames(f, layout->componentIndex("RSy_joint")) = -0.6;
  }
  return m;
}

}  // namespace

TEST(BvhToMmm, ThreejsPirouetteAgreesWithItsOwnForwardKinematics) {
  const BvhMotion bvh = readBvh(kBvhDir / "threejs_pirouette.bvh");
  const BvhSkeletonMapping mapping = builtinBvhMapping("threejs");
  const BvhToMmmResult r = bvhToMmm(bvh, mapping, {}, "threejs_pirouette.bvh");
  EXPECT_EQ(r.unit, BvhUnit::Centimetre);
  EXPECT_EQ(r.mm_per_unit, 10.0);
  EXPECT_NEAR(r.height_m, 1.64, 0.02);  // fitted to the limbs and trunk
  ASSERT_EQ(r.motion.frameCount(), 592);
  EXPECT_NEAR(timingOf(r.motion).rate_hz, 120.0, 0.01);
  EXPECT_LT(pelvisTiltDeg(r.motion, 0), 5.0);
  const BvhMmmAgreement a = compareBvhWithMmm(bvh, mapping, r, "threejs_pirouette.bvh");
  report("threejs pirouette", a);
  report("  its rest pose alone", compareBvhWithMmm(restOnly(bvh), mapping, bvhToMmm(restOnly(bvh), mapping), "rest"));
  ASSERT_EQ(a.names.size(), 5u);
  EXPECT_LT(a.rms_mm_all, 90.0);
  EXPECT_LT(a.max_mm_all, 160.0);
  for (size_t i = 0; i < a.names.size(); ++i) EXPECT_LT(a.rms_mm[i], 125.0) << a.names[i];
  // Joints whose DoF are complete reach the BVH's segment orientation exactly.
  const LayoutPtr& layout = mmmLayout();
  for (const char* full : {"RT", "P", "VT6", "VC7", "SB", "LA", "RA", "LW", "RW"}) {
    const int j = static_cast<int>(&layout->at(full) - layout->joints().data());
    EXPECT_LT(r.residual_rad.col(j).maxCoeff(), 1e-9) << full;
  }
}

TEST(BvhToMmm, CmuWalkAgreesWithItsOwnForwardKinematics) {
  const BvhMotion bvh = readBvh(kBvhDir / "cmu_131_01.bvh");
  const BvhSkeletonMapping mapping = builtinBvhMapping("cmu");
  const BvhToMmmResult r = bvhToMmm(bvh, mapping, {}, "cmu_131_01.bvh");
  EXPECT_EQ(r.unit, BvhUnit::Unknown);
  EXPECT_EQ(r.height_m, 1.75);
  ASSERT_FALSE(r.warnings.empty());
  EXPECT_NE(r.warnings[0].find("unit unknown"), std::string::npos);
  ASSERT_EQ(r.motion.frameCount(), 994);
  EXPECT_NEAR(timingOf(r.motion).rate_hz, 1.0 / 0.0083333, 1e-6);
  // Upright throughout (the dance-like walk tilts the BVH's own Hips by up to ~22°).
  for (int f = 0; f < r.motion.frameCount(); f += 50) EXPECT_LT(pelvisTiltDeg(r.motion, f), 25.0) << f;
  const BvhMmmAgreement a = compareBvhWithMmm(bvh, mapping, r, "cmu_131_01.bvh");
  report("cmu 131_01", a);
  report("  its rest pose alone", compareBvhWithMmm(restOnly(bvh), mapping, bvhToMmm(restOnly(bvh), mapping), "rest"));
  EXPECT_LT(a.rms_mm_all, 90.0);
  EXPECT_LT(a.max_mm_all, 180.0);
  for (size_t i = 0; i < a.names.size(); ++i) EXPECT_LT(a.rms_mm[i], 110.0) << a.names[i];
  // The walk goes somewhere: the root travels over a metre.
  const int last = r.motion.frameCount() - 1;
  EXPECT_GT(std::hypot(r.motion.frames(last, 0) - r.motion.frames(0, 0), r.motion.frames(last, 1) - r.motion.frames(0, 1)), 1000.0);
}

TEST(BvhToMmm, MmmToBvhToMmmRoundTripsWithin1e9) {
  const Motion original = syntheticMmm(400);
  for (const BvhUnit unit : {BvhUnit::Centimetre, BvhUnit::Millimetre}) {
    MmmToBvhOptions options;
    options.height_m = 1.68;
    options.unit = unit;
    const fs::path path = fs::temp_directory_path() / ("mmmsim_bvh_roundtrip_" + std::to_string(::getpid()) + ".bvh");
    const std::vector<std::string> warnings = writeMmmAsBvh(path, original, options);
    EXPECT_TRUE(warnings.empty());
    const BvhMotion bvh = readBvh(path);
    fs::remove(path);
    EXPECT_EQ(bvh.skeleton.jointCount(), 19);
    EXPECT_EQ(bvh.skeleton.channel_count, 6 + 18 * 3);
    EXPECT_EQ(bvh.frame_time_s, 0.01);
    const BvhSkeletonMapping mapping = detectBvhMapping(bvh.skeleton, "roundtrip.bvh");
    EXPECT_EQ(mapping.name, "mmm");
    const BvhToMmmResult back = bvhToMmm(bvh, mapping);
    EXPECT_NEAR(back.height_m, 1.68, 1e-12);
    EXPECT_EQ(back.unit, unit);
    ASSERT_EQ(back.motion.frameCount(), original.frameCount());
    double angle_err = 0, position_err = 0, time_err = 0;
    for (int f = 0; f < original.frameCount(); ++f) {
      time_err = std::max(time_err, std::abs(back.motion.timestamps_ms[f] - original.timestamps_ms[f]));
      for (int i = 0; i < original.dof(); ++i) {
        const double e = std::abs(back.motion.frames(f, i) - original.frames(f, i));
        (i < 3 ? position_err : angle_err) = std::max(i < 3 ? position_err : angle_err, e);
      }
    }
    std::printf("MMM → BVH (%s) → MMM: max angle error %.3g rad, root position %.3g mm, time %.3g ms\n", bvhUnitName(unit), angle_err,
                position_err, time_err);
    EXPECT_LT(angle_err, 1e-9);
    EXPECT_LT(position_err, 1e-9);
    EXPECT_LT(time_err, 1e-9);
    // And the forward kinematics of both agree to round-off.
    EXPECT_LT(compareBvhWithMmm(bvh, mapping, back).max_mm_all, 1e-6);
  }
}

TEST(BvhToMmm, RealKitMotionThroughBvhComesBackWithin1e9) {
  const KitImport kit = readKitAsMmm(fs::path(MMMSIM_SHARED_DIR) / "data/external/mmm/kitml_00001_mmm.xml");
  MmmToBvhOptions options;
  options.height_m = *kit.height_m;
  const BvhMotion bvh = parseBvh(formatMmmAsBvh(kit.motion, options).text, "kitml_00001.bvh");
  const BvhToMmmResult back = bvhToMmm(bvh, builtinBvhMapping("mmm"));
  EXPECT_NEAR(back.height_m, 1.82, 1e-12);
  double err = 0;
  for (int f = 0; f < kit.motion.frameCount(); ++f)
    for (int i = 0; i < kit.motion.dof(); ++i) err = std::max(err, std::abs(back.motion.frames(f, i) - kit.motion.frames(f, i)));
  std::printf("kitml_00001 → BVH → MMM: max error %.3g (rad / mm)\n", err);
  EXPECT_LT(err, 1e-9);
}

TEST(BvhToMmm, WrittenBvhIsReadableAndNamesTheMmmSkeleton) {
  const MmmBvhText t = formatMmmAsBvh(syntheticMmm(3));
  EXPECT_EQ(t.text.rfind("HIERARCHY\nROOT root\n{\n\tOFFSET 0 0 0\n\tCHANNELS 6 Xposition Yposition Zposition Xrotation Yrotation Zrotation\n", 0), 0u);
  const BvhMotion m = parseBvh(t.text, "written.bvh");
  EXPECT_EQ(m.skeleton.endSiteCount(), 5);  // head top, two fingertips, two toes
  EXPECT_NEAR(bvhRestExtent(m.skeleton, Axis::Y), 175.0, 1e-9);  // H in cm: sole to head top
  EXPECT_EQ(bvhGuessUnit(m.skeleton, Axis::Y), BvhUnit::Centimetre);
  // The left arm is on the BVH's +x side (x = the subject's left).
  EXPECT_GT(m.skeleton.joints[m.skeleton.find("LS")].offset.x(), 0.0);
  // Irregular timestamps are reported, not hidden.
  Motion irregular = syntheticMmm(5);
  irregular.timestamps_ms[4] = 100;
  EXPECT_FALSE(formatMmmAsBvh(irregular).warnings.empty());
  Motion bad = syntheticMmm(2);
  bad.frames(1, 7) = NAN;
  EXPECT_THROW(formatMmmAsBvh(bad), InputError);
}

TEST(BvhToMmm, MappingErrorsNameTheFile) {
  const BvhMotion bvh = readBvh(kBvhDir / "cmu_131_01.bvh");
  // A mapping naming a joint the BVH lacks.
  BvhSkeletonMapping wrong = builtinBvhMapping("threejs");
  try {
    bvhToMmm(bvh, wrong, {}, "cmu_131_01.bvh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "builtin:threejs: the mapping names BVH joint 'hip', which cmu_131_01.bvh does not have");
  }
  // Alternatives are all named.
  try {
    bvhToMmm(bvh, builtinBvhMapping("mixamo"), {}, "cmu_131_01.bvh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "builtin:mixamo: the mapping names BVH joint 'mixamorig:Hips', which cmu_131_01.bvh does not have");
  }
  // Malformed JSON: line and column.
  try {
    parseBvhMapping("{\n  \"name\": \"x\",\n  \"joints\": [\n    {\"mmm\": \"RT\" \"bvh\": \"Hips\"}\n  ]\n}\n", "map.json");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("map.json:4:", 0), 0u) << e.what();
  }
  EXPECT_THROW(parseBvhMapping(R"({"name": "x", "joints": [{"mmm": "Elbow", "bvh": "a"}]})", "map.json"), InputError);
  EXPECT_THROW(parseBvhMapping(R"({"name": "x", "joints": [{"mmm": "RT", "bvh": "a", "colour": 1}]})", "map.json"), InputError);
  EXPECT_THROW(parseBvhMapping(R"({"name": "x", "up": "+y", "forward": "-y", "joints": [{"mmm": "RT", "bvh": "a"}]})", "map.json"), InputError);
  EXPECT_THROW(builtinBvhMapping("nope"), UsageError);
  // Detection: the CMU file gets the CMU mapping, the three.js one the three.js mapping.
  EXPECT_EQ(detectBvhMapping(bvh.skeleton, "cmu").name, "cmu");
  EXPECT_EQ(detectBvhMapping(readBvh(kBvhDir / "threejs_pirouette.bvh").skeleton, "t").name, "threejs");
  BvhSkeleton lone;
  BvhJoint pelvis;
  pelvis.name = "Pelvis";
  lone.joints.push_back(pelvis);
  EXPECT_THROW(detectBvhMapping(lone, "lone.bvh"), InputError);
}

TEST(BvhToMmm, ShippedMappingFilesParse) {
  for (const char* name : {"cmu", "threejs", "mmm", "mixamo", "hips"}) {
    const BvhSkeletonMapping from_file = readBvhMapping(fs::path(MMMSIM_SOURCE_DIR) / "converters/bvh/mappings" / (std::string(name) + ".json"));
    const BvhSkeletonMapping built_in = builtinBvhMapping(name);
    EXPECT_EQ(from_file.joints.size(), built_in.joints.size()) << name;
    EXPECT_EQ(from_file.joints.front().bvh, built_in.joints.front().bvh) << name;
    EXPECT_EQ(from_file.R_mmm_bvh, built_in.R_mmm_bvh) << name;
    // y up, facing +z: BVH x is the subject's left, so MMM x (right) = −BVH x.
    EXPECT_EQ(built_in.R_mmm_bvh * Eigen::Vector3d::UnitX(), Eigen::Vector3d(-1, 0, 0)) << name;
  }
}

namespace {

// The real files renamed into other exporters' namings (same skeleton, same motion): cmu_131_01
// is exactly CMU's MotionBuilder-friendly BVH with cgspeed's other names; the three.js pirouette
// (T-pose rest, cm) becomes a Mixamo rig.
const std::map<std::string, std::string> kCmuToHipsNames = {
    {"LeftHip", "LeftUpLeg"},       {"LeftKnee", "LeftLeg"},          {"LeftAnkle", "LeftFoot"},     {"LeftToe", "LeftToeBase"},
    {"RightHip", "RightUpLeg"},     {"RightKnee", "RightLeg"},        {"RightAnkle", "RightFoot"},   {"RightToe", "RightToeBase"},
    {"lowerback", "LowerBack"},     {"Chest", "Spine"},               {"Chest2", "Spine1"},          {"lowerneck", "Neck"},
    {"Neck", "Neck1"},              {"LeftCollar", "LeftShoulder"},   {"LeftShoulder", "LeftArm"},   {"LeftElbow", "LeftForeArm"},
    {"LeftWrist", "LeftHand"},      {"lhand", "LeftFingerBase"},      {"LFingers", "LeftHandIndex1"}, {"RightCollar", "RightShoulder"},
    {"RightShoulder", "RightArm"},  {"RightElbow", "RightForeArm"},   {"RightWrist", "RightHand"},   {"rhand", "RightFingerBase"},
    {"RFingers", "RightHandIndex1"}};
const std::map<std::string, std::string> kThreejsToMixamoNames = {
    {"hip", "Hips"},          {"abdomen", "Spine"},     {"chest", "Spine1"},         {"neck", "Neck"},
    {"head", "Head"},         {"lCollar", "LeftShoulder"}, {"lShldr", "LeftArm"},    {"lForeArm", "LeftForeArm"},
    {"lHand", "LeftHand"},    {"lMid1", "LeftHandMiddle1"}, {"rCollar", "RightShoulder"}, {"rShldr", "RightArm"},
    {"rForeArm", "RightForeArm"}, {"rHand", "RightHand"}, {"rMid1", "RightHandMiddle1"}, {"lThigh", "LeftUpLeg"},
    {"lShin", "LeftLeg"},     {"lFoot", "LeftFoot"},    {"rThigh", "RightUpLeg"},    {"rShin", "RightLeg"},
    {"rFoot", "RightFoot"}};

// Renames through the file text, so the reader builds its own index of the new names.
BvhMotion renamed(const fs::path& file, const std::map<std::string, std::string>& names, const std::string& prefix) {
  std::ifstream in(file);
  std::string line, text;
  while (std::getline(in, line)) {
    for (const char* keyword : {"ROOT ", "JOINT "}) {
      const size_t k = line.find(keyword);
      if (k == std::string::npos) continue;
      const size_t start = k + std::strlen(keyword);
      std::string name = line.substr(start);
      while (!name.empty() && (name.back() == '\r' || name.back() == ' ')) name.pop_back();
      const auto it = names.find(name);
      line = line.substr(0, start) + prefix + (it == names.end() ? name : it->second);
    }
    text += line + "\n";
  }
  return parseBvh(text, file.filename().string() + " (renamed)");
}

// Converting the renamed file with the detected mapping gives the original's motion: every MMM
// angle equal (1e-9) except those of `differing` joints, and the FK agreement within tolerance_mm.
void expectSameConversion(const BvhMotion& original, const std::string& original_mapping, const BvhMotion& renamed_bvh,
                          const std::string& expected_mapping, const std::set<std::string>& differing, double tolerance_mm) {
  const BvhSkeletonMapping m0 = builtinBvhMapping(original_mapping);
  const BvhSkeletonMapping m1 = detectBvhMapping(renamed_bvh.skeleton, "renamed.bvh");
  ASSERT_EQ(m1.name, expected_mapping);
  const BvhToMmmResult r0 = bvhToMmm(original, m0), r1 = bvhToMmm(renamed_bvh, m1, {}, "renamed.bvh");
  EXPECT_NEAR(r1.height_m, r0.height_m, 1e-9);
  ASSERT_EQ(r1.motion.frameCount(), r0.motion.frameCount());
  const LayoutPtr& layout = mmmLayout();
  for (const JointSpec& joint : layout->joints()) {
    if (differing.count(joint.name)) continue;
    for (int c = joint.offset; c < joint.offset + joint.dof(); ++c)
      EXPECT_LT((r1.motion.frames.col(c) - r0.motion.frames.col(c)).cwiseAbs().maxCoeff(), 1e-9) << layout->componentName(c);
  }
  const BvhMmmAgreement a0 = compareBvhWithMmm(original, m0, r0), a1 = compareBvhWithMmm(renamed_bvh, m1, r1);
  report(expected_mapping + " (renamed " + original_mapping + ")", a1);
  ASSERT_EQ(a1.names, a0.names);
  for (size_t i = 0; i < a0.names.size(); ++i) EXPECT_NEAR(a1.rms_mm[i], a0.rms_mm[i], tolerance_mm) << a0.names[i];
}

}  // namespace

TEST(BvhMappings, HipsNamingOfTheCmuWalkIsDetectedAndConvertsLikeTheCmuMapping) {
  const BvhMotion cmu = readBvh(kBvhDir / "cmu_131_01.bvh");
  const BvhMotion hips = renamed(kBvhDir / "cmu_131_01.bvh", kCmuToHipsNames, "");
  ASSERT_EQ(hips.skeleton.find("LeftForeArm"), cmu.skeleton.find("LeftElbow"));
  // The head is aligned "none" in the hips mapping, "bone" in the CMU one; everything else is the same.
  expectSameConversion(cmu, "cmu", hips, "hips", {"SB"}, 15.0);
}

TEST(BvhMappings, MixamoRigIsDetectedByItsPrefixAndConvertsLikeTheThreejsMapping) {
  const BvhMotion threejs = readBvh(kBvhDir / "threejs_pirouette.bvh");
  const BvhMotion mixamo = renamed(kBvhDir / "threejs_pirouette.bvh", kThreejsToMixamoNames, "mixamorig:");
  ASSERT_EQ(mixamo.skeleton.joints[0].name, "mixamorig:Hips");
  // Same skeleton and alignment choices (the chest Spine1 stands in for the missing Spine2).
  expectSameConversion(threejs, "threejs", mixamo, "mixamo", {}, 1e-6);
  // Without the prefix the same file is the hips naming.
  EXPECT_EQ(detectBvhMapping(renamed(kBvhDir / "threejs_pirouette.bvh", kThreejsToMixamoNames, "").skeleton, "x").name, "hips");
}

TEST(BvhMappings, AnUnmappableSkeletonNamesTheJointsItLacks) {
  std::map<std::string, std::string> names = kThreejsToMixamoNames;
  names["lForeArm"] = "LeftLowerArm";
  names["rForeArm"] = "RightLowerArm";
  const BvhMotion bvh = renamed(kBvhDir / "threejs_pirouette.bvh", names, "mixamorig:");
  try {
    detectBvhMapping(bvh.skeleton, "lower_arm.bvh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "lower_arm.bvh: no built-in skeleton mapping fits this BVH skeleton (root 'mixamorig:Hips'): the nearest, 'mixamo', "
              "needs mixamorig:LeftForeArm, mixamorig:RightForeArm; give a mapping file (see converters/bvh/mappings/)");
  }
  const std::vector<std::string> unprefixed = missingBvhPoints(builtinBvhMapping("hips"), bvh.skeleton);  // all lack the prefix
  ASSERT_EQ(unprefixed.size(), 21u);
  EXPECT_EQ(unprefixed[0], "Hips");
  EXPECT_EQ(unprefixed[1], "LowerBack|Spine");
}

TEST(BvhMappings, ARestPoseThatIsNotUprightIsRefused) {
  // LAFAN1-like: the zero pose with every bone along its joint's x axis (legs and spine alike).
  BvhMotion bvh = renamed(kBvhDir / "threejs_pirouette.bvh", kThreejsToMixamoNames, "");
  for (BvhJoint& j : bvh.skeleton.joints)
    if (j.offset.norm() > 0) j.offset = Eigen::Vector3d(j.offset.norm(), 0, 0);
  try {
    bvhToMmm(bvh, detectBvhMapping(bvh.skeleton, "lafan_like.bvh"), {}, "lafan_like.bvh");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("lafan_like.bvh: the BVH rest pose is not upright: root → head (Head) is 90° from up", 0), 0u)
        << e.what();
  }
}

TEST(BvhMappings, ExtendsAndPrefixAndAlternativesAreChecked) {
  const BvhSkeletonMapping m = parseBvhMapping(R"({"name": "studio", "extends": "hips", "prefix": "Char1:"})", "studio.json");
  EXPECT_EQ(m.name, "studio");
  ASSERT_EQ(m.joints.size(), builtinBvhMapping("hips").joints.size());
  EXPECT_EQ(m.joints[1].bvh, (BvhNames{"Char1:LowerBack", "Char1:Spine"}));
  EXPECT_EQ(m.joints[8].end, (BvhNames{"Char1:LeftHandMiddle1", "Char1:LeftHandIndex1", "Char1:LeftHand/End Site"}));
  for (const char* bad : {R"({"name": "x", "extends": "nope"})", R"({"name": "x", "extends": 3})",
                          R"({"name": "x", "joints": [{"mmm": "RT", "bvh": []}]})", R"({"name": "x", "joints": [{"mmm": "RT", "bvh": ["a", 1]}]})",
                          R"({"name": "x", "joints": [{"mmm": "RT", "bvh": [""]}]})"})
    EXPECT_THROW(parseBvhMapping(bad, "bad.json"), InputError) << bad;
}

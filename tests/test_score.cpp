// Converter accuracy scored in MuJoCo: with f2 the torso, head, upper-arm, forearm and hand
// frames of the two MuJoCo models agree to < 1e-6° for in-limit ARMAR-III configurations taken
// to the MMM and back, and for unclamped human motions; clamping and the differing structures
// (root, neck) show up as reported errors.
#include <gtest/gtest.h>

#include <random>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/validate/converter_score.hpp"
#include "retarget_fixtures.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;

namespace {

using test::kinematicArmar3;
using test::kinematicMmm;

struct Models {
  models::ModelDescription mmm = kinematicMmm();
  models::ModelDescription armar = kinematicArmar3();
};
const Models& models_() {
  static const Models m;
  return m;
}

double worstExact(const ConverterScore& s) {
  double w = 0;
  for (const SegmentScore& g : s.segments)
    if (g.exact_by_structure) w = std::max(w, g.summary.max);
  return w;
}
const SegmentScore& segment(const ConverterScore& s, const std::string& name) {
  for (const SegmentScore& g : s.segments)
    if (g.segment == name) return g;
  throw std::runtime_error("no segment " + name);
}

}  // namespace

TEST(Score, Summary) {
  const Summary s = summarize({4, 1, 3, 2, 5});
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.max, 5);
  EXPECT_DOUBLE_EQ(s.p95, 4.8);  // position 0.95·4 = 3.8 between 4 and 5
  EXPECT_DOUBLE_EQ(summarize({}).max, 0);
}

TEST(Score, InLimitRobotConfigurationsCorrespondExactlyInMuJoCo) {
  const Models& m = models_();
  const converters::ArmarToMmm inverse(m.armar, m.mmm);
  const auto& c = inverse.correspondence();
  std::mt19937_64 rng(99);
  Motion armar(models::armar3Layout(), 10000);
  for (int f = 0; f < armar.frameCount(); ++f) {
    armar.timestamps_ms[static_cast<size_t>(f)] = f;
    armar.frames.row(f) = test::randomInLimitArmar(rng, c).transpose();
  }
  const ConverterScore s = scoreMmmToArmar(inverse.convert(armar), m.mmm, m.armar);
  EXPECT_EQ(s.frames, 10000);
  EXPECT_EQ(s.marked_frames, 0);
  ASSERT_EQ(s.segments.size(), 10u);
  for (const SegmentScore& g : s.segments) {
    std::printf("  %-11s max %.3g deg\n", g.segment.c_str(), g.summary.max);
    EXPECT_LT(g.summary.max, 1e-6) << g.segment;  // here even root and neck correspond (level root, pure SB flexion)
  }
  for (const HandScore& h : s.hands) {
    EXPECT_GT(h.summary.max, 0.0);  // the arms' proportions and offsets differ
    EXPECT_LT(h.summary.max, 0.5);
    EXPECT_NEAR(h.mmm_arm_length_mm, 0.333 * 1750, 1e-6);
    EXPECT_NEAR(h.armar_arm_length_mm, 550.7, 0.5);
  }
}

TEST(Score, HumanMotionUnclampedIsExactClampedShowsTheCost) {
  const Models& m = models_();
  // A smooth whole-body motion: leaning root, twisting torso (beyond ARMAR's ±45° hip yaw at
  // times), nodding and turning head, waving arms.
  const JointLayout& L = *mmmLayout();
  Motion mmm(mmmLayout(), 400);
  for (int f = 0; f < 400; ++f) {
    const double t = f / 100.0;
    mmm.timestamps_ms[static_cast<size_t>(f)] = 10.0 * f;
    auto q = mmm.frames.row(f);
    q[0] = 300 * t, q[1] = 100 * std::sin(t), q[2] = 930;
    q[L.at("RT").offset + 0] = 0.15 * std::sin(2 * t);
    q[L.at("RT").offset + 1] = 0.8 * t;
    q[L.at("VT6").offset + 1] = 1.0 * std::sin(1.5 * t);
    q[L.at("VC7").offset + 0] = 0.3 * std::sin(3 * t);
    q[L.at("SB").offset + 1] = 0.3 * std::sin(2.5 * t);
    q[L.at("LS").offset + 0] = 0.8 * std::sin(2 * t), q[L.at("LS").offset + 2] = 0.6;
    q[L.at("RS").offset + 0] = -0.5, q[L.at("RS").offset + 2] = -0.4 - 0.3 * std::sin(t);
    q[L.at("LE").offset] = 1.0 + 0.5 * std::sin(4 * t), q[L.at("LE").offset + 1] = 0.4;
    q[L.at("RE").offset] = 0.7, q[L.at("RW").offset + 1] = 0.5 * std::sin(3 * t);
  }
  const ConverterScore raw = scoreMmmToArmar(mmm, m.mmm, m.armar);
  EXPECT_LT(worstExact(raw), 1e-6);
  EXPECT_GT(raw.marked_frames, 0);  // the hip yaw leaves its range
  EXPECT_NEAR(raw.marked_share, double(raw.marked_frames) / 400, 1e-15);
  EXPECT_GT(segment(raw, "root").summary.max, 5.0);  // the root leans up to 8.6°; the platform cannot
  EXPECT_GT(segment(raw, "neck").summary.max, 1.0);  // SB turns: not a pure flexion

  const ConverterScore clamped = scoreMmmToArmar(mmm, m.mmm, m.armar, {true});
  EXPECT_TRUE(clamped.clamped);
  EXPECT_GT(clamped.clamped_frames, 0);
  EXPECT_GT(segment(clamped, "torso").summary.max, 5.0);  // the clamped hip yaw
  EXPECT_LT(segment(clamped, "torso").summary.median, 1e-6);  // frames inside the limits stay exact
}

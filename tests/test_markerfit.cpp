// markerfit: marker-set files, statistics, height estimate, and a fit of a
// subset of cmu_01_01.c3d against the accuracy bars (full-file figures: converters/markerfit/README.md).
#include <gtest/gtest.h>

#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/converters/markerfit/fit.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/sim/qpos_map.hpp"

namespace mf = mmmsim::markerfit;

namespace {
const char* kCmu = MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d";

const mmmsim::c3d::Capture& cmuCapture() {
  static const mmmsim::c3d::Capture capture = mmmsim::c3d::readC3d(kCmu);
  return capture;
}
}  // namespace

TEST(MarkerSet, BuiltinSetsLoadAndNameModelSites) {
  const auto model = mmmsim::sim::Model::fromDescription(mmmsim::models::buildMmm({}));
  for (const std::string name : {"cmu", "kit"}) {
    const mf::MarkerSet set = mf::loadMarkerSet(name);
    EXPECT_EQ(set.markers.size(), name == "cmu" ? 41u : 53u) << name;
    int init = 0;
    for (const auto& m : set.markers) {
      EXPECT_GE(model.siteId(m.site), 0) << name << ": " << m.site;
      EXPECT_GT(m.weight, 0.0);
      init += m.init;
    }
    EXPECT_GE(init, 4) << name;
  }
}

TEST(MarkerSet, CmuSetCoversTheFilesLabels) {
  const mf::MarkerSet set = mf::loadMarkerSet("cmu");
  for (const auto& m : set.markers) EXPECT_GE(cmuCapture().pointIndex(m.label), 0) << m.label;
}

TEST(MarkerSet, ParseErrorsNameLine) {
  EXPECT_THROW(mf::parseMarkerSet("", "x.txt"), mmmsim::InputError);
  try {
    mf::parseMarkerSet("# c\nA cmu_A 1\nB cmu_B -1\n", "x.txt");
    FAIL();
  } catch (const mmmsim::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("x.txt:3:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(mf::parseMarkerSet("A s 1\nA s 2\n", "x.txt"), mmmsim::InputError);
  EXPECT_THROW(mf::parseMarkerSet("A s one\n", "x.txt"), mmmsim::InputError);
  EXPECT_THROW(mf::parseMarkerSet("A s 1 rigid\n", "x.txt"), mmmsim::InputError);
  const mf::MarkerSet ok = mf::parseMarkerSet("A s 2.5 init # c\n\nB t 1\n", "x.txt");
  ASSERT_EQ(ok.markers.size(), 2u);
  EXPECT_TRUE(ok.markers[0].init);
  EXPECT_DOUBLE_EQ(ok.markers[0].weight, 2.5);
  EXPECT_THROW(mf::loadMarkerSet("/nonexistent/set.txt"), mmmsim::UsageError);
}

TEST(MarkerFit, StatsNearestRank) {
  const mf::Stats s = mf::statsOf({5, 1, 4, 2, 3});
  EXPECT_DOUBLE_EQ(s.median, 3);
  EXPECT_DOUBLE_EQ(s.mean, 3);
  EXPECT_DOUBLE_EQ(s.p95, 5);
  EXPECT_DOUBLE_EQ(s.max, 5);
}

TEST(MarkerFit, HeightEstimateIsPlausible) {
  const double h = mf::estimateHeight(cmuCapture(), mf::loadMarkerSet("cmu"));
  // The subject's height is not published; the estimate (2.00 m) is likely high (README), so this
  // only bounds it to a human range.
  EXPECT_GT(h, 1.5);
  EXPECT_LT(h, 2.1);
}

TEST(MarkerFit, CmuSubsetMeetsAccuracyBars) {
  // The first 2 s (240 frames); the calibration uses 20 of those frames only.
  // Three markers are hidden in frames 100..139 of the subset to check that such frames fit.
  mmmsim::c3d::Capture capture = cmuCapture();
  for (long f = 100; f < 140; ++f)
    for (const char* label : {"LFHD", "RSHO", "LKNE"}) capture.sample(f, capture.pointIndex(label)).residual_word = -1;
  mf::FitOptions opt;
  opt.first_frame = capture.first_frame;
  opt.last_frame = capture.first_frame + 239;
  opt.calibration_frames = 20;
  opt.calibration_rounds = 3;
  const mf::FitResult r = mf::fitCapture(capture, mf::loadMarkerSet("cmu"), opt);
  ASSERT_EQ(r.frames.size(), 240u);
  ASSERT_EQ(r.motion.frameCount(), 240);
  EXPECT_NEAR(r.motion.timestamps_ms[1] - r.motion.timestamps_ms[0], 1000.0 / 120.0, 1e-9);
  EXPECT_LT(r.rms_mm.median, 20.0);
  EXPECT_LT(r.rms_mm.p95, 30.0);
  // Frames where markers are missing are still fitted to the same standard.
  std::vector<double> missing_rms;
  for (const auto& f : r.frames)
    if (f.visible < static_cast<int>(r.markers.size())) missing_rms.push_back(f.rms_mm);
  ASSERT_GE(missing_rms.size(), 40u);
  EXPECT_LT(mf::statsOf(missing_rms).median, 20.0);
  // The fitted motion is finite and respects the joint limits of the model it was fitted with.
  EXPECT_TRUE(r.motion.frames.allFinite());
  mmmsim::models::MmmParams params;
  params.height_m = r.height_m;
  params.allowed_collisions = false;
  const auto model = mmmsim::sim::Model::fromDescription(mmmsim::models::buildMmm(params));
  const mmmsim::sim::QposMap qmap(mmmsim::mmmLayout(), model);
  Eigen::VectorXd qpos = Eigen::VectorXd::Zero(model->nq);
  int outside = 0;
  for (int f = 0; f < r.motion.frameCount(); ++f) {
    const Eigen::VectorXd row = r.motion.frames.row(f).transpose();
    qmap.toQpos(row, qpos);
    for (int j = 0; j < model->njnt; ++j)
      if (model->jnt_limited[j]) {
        const double v = qpos[model->jnt_qposadr[j]];
        outside += v < model->jnt_range[2 * j] - 1e-9 || v > model->jnt_range[2 * j + 1] + 1e-9;
      }
  }
  EXPECT_EQ(outside, 0);
}

TEST(MarkerFit, SolverNames) {
  EXPECT_EQ(mf::parseSolver("lm"), mf::Solver::Lm);
  EXPECT_EQ(mf::parseSolver("ceres"), mf::Solver::Ceres);
  EXPECT_STREQ(mf::solverName(mf::Solver::Ceres), "ceres");
  EXPECT_THROW(mf::parseSolver("LM "), mmmsim::UsageError);
}

TEST(MarkerFit, LmAndCeresAgreeOnTheSameFrames) {
  // Same residuals, bounds and Jacobians: on a calibrated slice both meet the bars and the
  // hand-written LM is not less accurate than Ceres.
  mf::FitOptions opt;
  opt.height_m = 2.0;
  opt.first_frame = cmuCapture().first_frame + 300;
  opt.last_frame = opt.first_frame + 59;
  opt.calibration_frames = 15;
  opt.calibration_rounds = 2;
  const auto set = mf::loadMarkerSet("cmu");
  opt.solver = mf::Solver::Lm;
  const mf::FitResult lm = mf::fitCapture(cmuCapture(), set, opt);
  opt.solver = mf::Solver::Ceres;
  const mf::FitResult ceres = mf::fitCapture(cmuCapture(), set, opt);
  EXPECT_EQ(lm.solver, mf::Solver::Lm);
  EXPECT_EQ(ceres.solver, mf::Solver::Ceres);
  EXPECT_LT(lm.rms_mm.median, 20.0);
  EXPECT_LT(ceres.rms_mm.median, 20.0);
  EXPECT_LT(lm.rms_mm.median, ceres.rms_mm.median + 1.0);
  // Warm-started LM frames need few iterations.
  double iterations = 0;
  for (const auto& f : lm.frames) iterations += f.iterations;
  EXPECT_LT(iterations / static_cast<double>(lm.frames.size()), 8.0);
}

// mmmsim fit end to end: usage/input errors (exit 2 naming the file and place, nothing written,
// an existing output left alone), a short fit of cmu_01_01.c3d (motion in the seed text format,
// MMM layout; JSON report with per-frame RMS/max/worst markers), frames with deleted markers in
// a copy written with the C3D writer, the progress output, both solvers, and the export of a
// fitted motion through `mmmsim convert --to armar3` and `mmmsim check --from mmm`.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "cli_runner.hpp"
#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace fs = std::filesystem;
using mmmsim::test::runCli;
using mmmsim::test::TempDir;

namespace {
const std::string kCmu = MMMSIM_SHARED_DIR "/data/external/c3d/cmu_01_01.c3d";

nlohmann::json readJson(const std::string& path) { return nlohmann::json::parse(mmmsim::readWholeFile(path)); }

/// The first `frames` frames of cmu_01_01 as a capture (C3D frame numbers kept).
mmmsim::c3d::Capture cmuHead(long frames) {
  mmmsim::c3d::Capture c = mmmsim::c3d::readC3d(kCmu);
  c.samples.resize(static_cast<size_t>(frames) * c.labels.size());
  c.last_frame = c.first_frame + frames - 1;
  return c;
}
}  // namespace

TEST(CliFit, BadArgumentsExitTwoAndWriteNothing) {
  TempDir d;
  const std::string out = d / "bad.txt";
  auto expectTwo = [&](const std::string& args, const std::string& needle) {
    const auto r = runCli("fit " + args + " --quiet --out " + out);
    EXPECT_EQ(r.exit_code, 2) << args << "\n" << r.out << r.err;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << "\n" << r.err;
  };
  expectTwo(kCmu + " --markerset nosuchset", "nosuchset");
  expectTwo(kCmu + " --markerset cmu --frames 5:10", "frames 5:10");
  expectTwo(kCmu + " --markerset cmu --frames abc", "--frames");
  expectTwo(kCmu + " --markerset cmu --height 0.3", "--height");
  expectTwo(kCmu + " --markerset cmu --height nan", "--height");
  expectTwo(kCmu + " --markerset cmu --height -1", "--height");
  expectTwo(kCmu + " --markerset cmu --solver gauss", "gauss");
  expectTwo("/nonexistent.c3d --markerset cmu", "/nonexistent.c3d");
  // The KIT set on a CMU file: most labels are missing; the message lists them.
  expectTwo(kCmu + " --markerset kit", kCmu + ": POINT:LABELS: only");
  // A marker-set file naming a site the model lacks.
  mmmsim::writeFileAtomically(d / "set.txt",
                              "LFWT cmu_LFWT 1 init\nRFWT cmu_RFWT 1 init\nLBWT cmu_LBWT 1 init\nRBWT no_such_site 1 init\n"
                              "C7 cmu_C7 1\nT10 cmu_T10 1\n");
  expectTwo(kCmu + " --markerset " + (d / "set.txt"), "no_such_site");
  EXPECT_FALSE(fs::exists(out));
}

TEST(CliFit, MissingRequiredLabelsNameTheFileAndLabels) {
  TempDir d;
  mmmsim::c3d::Capture c = cmuHead(20);
  for (const char* label : {"LFWT", "RFWT", "LBWT", "RBWT", "C7", "T10"}) c.labels[static_cast<size_t>(c.pointIndex(label))] += "_x";
  const std::string file = d / "renamed.c3d", out = d / "motion.txt";
  mmmsim::c3d::writeC3d(file, c);
  // An existing output is left as it was.
  mmmsim::writeFileAtomically(out, "old\n");
  const auto r = runCli("fit " + file + " --markerset cmu --quiet --out " + out);
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find(file + ": POINT:LABELS:"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("LFWT, RFWT, LBWT, RBWT, C7, T10"), std::string::npos) << r.err;
  EXPECT_EQ(mmmsim::readWholeFile(out), "old\n");
}

TEST(CliFit, ShortFitWritesMotionAndReport) {
  TempDir d;
  const std::string out = d / "motion.txt", report = d / "fit.json";
  const auto r = runCli("fit " + kCmu + " --markerset cmu --frames 40:159 --quiet --out " + out + " --report " + report);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(r.err.find("fit ["), std::string::npos) << "--quiet shows no progress";
  // The motion reads back in the MMM layout: 120 frames at 120 Hz, finite.
  const mmmsim::Motion m = mmmsim::readMotionText(out, mmmsim::mmmLayout());
  ASSERT_EQ(m.frameCount(), 120);
  EXPECT_EQ(m.layout->dof(), 52);
  EXPECT_NEAR(m.timestamps_ms[119] - m.timestamps_ms[0], 119 * 1000.0 / 120.0, 1e-6);
  EXPECT_TRUE(m.frames.allFinite());
  // No temporary files left next to the outputs.
  int files = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(d.path)) ++files;
  EXPECT_EQ(files, 2);

  const nlohmann::json j = readJson(report);
  EXPECT_EQ(j["solver"], "lm");
  // No --height: estimated, then the best of estimate × 0.85..1.05.
  EXPECT_TRUE(j["height_estimated"].get<bool>());
  EXPECT_TRUE(j["height_searched"].get<bool>());
  const double h = j["height_m"], h0 = j["height_estimate_m"];
  EXPECT_GE(h, 0.85 * h0 - 1e-9);
  EXPECT_LE(h, 1.05 * h0 + 1e-9);
  EXPECT_EQ(j["frames_fitted"], 120);
  ASSERT_EQ(j["frames"].size(), 120u);
  EXPECT_EQ(j["frames"][0]["frame"], 40);
  EXPECT_LT(j["summary"]["rms_mm"]["median"].get<double>(), 20.0);
  EXPECT_LT(j["summary"]["rms_mm"]["p95"].get<double>(), 30.0);
  EXPECT_EQ(j["markers"].size(), 41u);
  for (const auto& f : j["frames"]) {
    const double rms = f["rms_mm"], mx = f["max_mm"];
    EXPECT_GT(rms, 0.0);
    EXPECT_GE(mx, rms);
    ASSERT_EQ(f["worst"].size(), 3u);
    EXPECT_DOUBLE_EQ(f["worst"][0]["error_mm"].get<double>(), mx);
    EXPECT_GE(f["worst"][0]["error_mm"].get<double>(), f["worst"][1]["error_mm"].get<double>());
    EXPECT_FALSE(f["worst"][0]["label"].get<std::string>().empty());
  }
}

TEST(CliFit, FramesWithDeletedMarkersStillFitAndProgressIsShown) {
  TempDir d;
  mmmsim::c3d::Capture c = cmuHead(240);
  // Frames 60..119 of the copy lose a head, a shoulder, a knee and a wrist marker.
  for (long f = 60; f < 120; ++f)
    for (const char* label : {"LFHD", "RSHO", "LKNE", "RWRA"}) c.sample(f, c.pointIndex(label)).residual_word = -1;
  const std::string file = d / "holes.c3d", out = d / "motion.txt", report = d / "fit.json";
  mmmsim::c3d::writeC3d(file, c);
  const auto r = runCli("fit " + file + " --markerset cmu --out " + out + " --report " + report);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Not a terminal: one progress line per 10 %, ending at 100 %.
  EXPECT_NE(r.err.find("fit: 100% (240/240)"), std::string::npos) << r.err;
  const nlohmann::json j = readJson(report);
  ASSERT_EQ(j["frames"].size(), 240u);
  EXPECT_EQ(j["summary"]["frames_with_missing_markers"], 60);
  std::vector<double> hole_rms;
  for (const auto& f : j["frames"]) {
    if (f["visible"].get<int>() < 41) {
      EXPECT_EQ(f["visible"], 37);
      hole_rms.push_back(f["rms_mm"]);
      for (const auto& w : f["worst"]) EXPECT_NE(w["label"], "LFHD");
    }
  }
  ASSERT_EQ(hole_rms.size(), 60u);
  std::sort(hole_rms.begin(), hole_rms.end());
  EXPECT_LT(hole_rms[30], 20.0);
  EXPECT_LT(hole_rms.back(), 30.0);
}

TEST(CliFit, CeresSolverGivesTheSameQuality) {
  TempDir d;
  const std::string out = d / "motion.txt", report = d / "fit.json";
  const auto r = runCli("fit " + kCmu + " --markerset cmu --frames 40:99 --solver ceres --quiet --out " + out + " --report " + report);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const nlohmann::json j = readJson(report);
  EXPECT_EQ(j["solver"], "ceres");
  EXPECT_LT(j["summary"]["rms_mm"]["median"].get<double>(), 20.0);
}

TEST(CliFit, FittedMotionExportsToArmar3AndChecks) {
  TempDir d;
  const std::string motion = d / "motion.txt", armar = d / "armar3.txt", report = d / "check.json";
  const auto fit = runCli("fit " + kCmu + " --markerset cmu --frames 40:139 --quiet --out " + motion);
  ASSERT_EQ(fit.exit_code, 0) << fit.err;
  const auto conv = runCli("convert " + motion + " " + armar + " --from mmm --to armar3");
  EXPECT_TRUE(conv.exit_code == 0 || conv.exit_code == 1) << conv.exit_code << "\n" << conv.out << conv.err;
  EXPECT_NE(conv.exit_code, 2);
  EXPECT_TRUE(fs::exists(armar));
  const auto chk = runCli("check --robot armar3 --from mmm " + motion + " --report " + report);
  ASSERT_TRUE(chk.exit_code == 0 || chk.exit_code == 1) << chk.exit_code << "\n" << chk.out << chk.err;
  const nlohmann::json j = readJson(report);
  ASSERT_TRUE(j.contains("verdict"));
  EXPECT_EQ(j["verdict"], chk.exit_code == 0 ? "pass" : "fail");
  EXPECT_EQ(j["converted_from"], "mmm");
}

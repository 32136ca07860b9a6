// The per-frame diagnostics CSV (diagnostics.hpp) on a fabricated run: the truth is a known hmc
// configuration, the estimate that configuration moved by known offsets; the CSV's error columns
// must give those offsets in the left camera frame, its cue columns the measured point minus the
// truth's skin centroid, and its flags the measurement's.
#include <gtest/gtest.h>

#include <sstream>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/joint_layout.hpp"
#include "mmmsim/tracker/diagnostics.hpp"

using namespace mmmsim;
using namespace mmmsim::tracker;

namespace {

std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream l(line);
    while (std::getline(l, cell, ',')) cells.push_back(cell);
    if (!line.empty() && line.back() == ',') cells.emplace_back();
    rows.push_back(cells);
  }
  return rows;
}

struct Fixture {
  StereoSequence seq;
  TrackRun run;
  Eigen::Matrix3d R_cam_world;
  Fixture() {
    Eigen::Matrix3d R_world_cam;
    R_world_cam.col(0) = Eigen::Vector3d(1, 0, 0);
    R_world_cam.col(1) = Eigen::Vector3d(0, 0, -1);
    R_world_cam.col(2) = Eigen::Vector3d(0, 1, 0);
    R_cam_world = R_world_cam.transpose();
    seq.rig = makeIdealRig(640, 480, 533, 0.093, R_world_cam, Eigen::Vector3d(0, 0, 1.2));
    run.geometry = HmcGeometry::fromHeight(1.75);
    run.geometry.updateSkinCentroids(true);
    const int frames = 3;
    seq.truth.emplace();
    seq.truth_hmc = Motion(hmcLayout(), frames);
    for (int f = 0; f < frames; ++f) {
      HmcState q = HmcState::Zero();
      q << 0.05 * f, 2.3, 0.53 * 1.75, 0, 3.14159, 0, 0.6, 0.0, 0.3 + 0.1 * f, 1.2, 0.2, 0.0, -1.3, 0.5;
      seq.truth_hmc->frames.row(f) = toHmcFileVector(q).transpose();
      HmcPose truth;
      forwardKinematics(run.geometry, q, truth);
      TruthFrame t;
      t.fill(Eigen::Vector3d::Zero());
      t[static_cast<size_t>(TruthPoint::LeftHand)] = truth.p_world_hand_m[0];
      t[static_cast<size_t>(TruthPoint::RightHand)] = truth.p_world_hand_m[1];
      t[static_cast<size_t>(TruthPoint::LeftElbow)] = truth.p_world_elbow_m[0];
      t[static_cast<size_t>(TruthPoint::RightElbow)] = truth.p_world_elbow_m[1];
      seq.truth->push_back(t);
      FrameResult r{};
      r.q = q;
      r.pose = truth;
      r.pose.p_world_hand_m[0] += Eigen::Vector3d(0.01 * (f + 1), 0.0, 0.0);  // world x = camera x
      r.pose.p_world_elbow_m[1] += Eigen::Vector3d(0.0, 0.05, 0.0);           // world y = camera depth
      Measurement& m = r.measurement;
      m.valid[kLeftHand] = true;
      m.p_world_m[kLeftHand] = truth.p_world_hand_cue_m[0] + Eigen::Vector3d(0, 0, 0.02);  // world z = −camera y
      m.length_m[kLeftHand] = 0.3;
      m.tip_valid[0] = f == 1;
      m.out_of_view[1] = f == 2;
      run.frames.push_back(r);
      run.poses.push_back(r.pose);
    }
  }
};

}  // namespace

TEST(TrackerDiagnostics, ErrorsAreTheEstimateMinusTheTruthInTheLeftCameraFrame) {
  const Fixture fx;
  const auto rows = parseCsv(diagnosticsCsv(fx.run, fx.seq));
  ASSERT_EQ(rows.size(), 1u + 3u * 2u);
  ASSERT_EQ(rows[0].size(), 18u);
  EXPECT_EQ(rows[0][9], "hand_err_x_mm");
  for (int f = 0; f < 3; ++f) {
    const auto& left = rows[static_cast<size_t>(1 + 2 * f)];
    const auto& right = rows[static_cast<size_t>(2 + 2 * f)];
    ASSERT_EQ(left.size(), 18u);
    ASSERT_EQ(right.size(), 18u);
    EXPECT_EQ(left[0], std::to_string(f));
    EXPECT_EQ(left[1], "left");
    EXPECT_EQ(right[1], "right");
    // Left hand 10·(f+1) mm along camera x; right elbow 50 mm in depth.
    EXPECT_NEAR(std::stod(left[9]), 10.0 * (f + 1), 0.06);
    EXPECT_NEAR(std::stod(left[10]), 0.0, 0.06);
    EXPECT_NEAR(std::stod(left[11]), 0.0, 0.06);
    EXPECT_NEAR(std::stod(right[14]), 50.0, 0.06);
    EXPECT_NEAR(std::stod(right[12]), 0.0, 0.06);
    // Measured left centroid 20 mm above the truth's skin centroid: camera y is down.
    EXPECT_NEAR(std::stod(left[15]), 0.0, 0.06);
    EXPECT_NEAR(std::stod(left[16]), -20.0, 0.06);
    EXPECT_NEAR(std::stod(left[17]), 0.0, 0.06);
    EXPECT_EQ(right[15], "");  // not measured
    EXPECT_EQ(left[2], "1");
    EXPECT_EQ(right[2], "0");
    EXPECT_EQ(left[5], f == 1 ? "1" : "0");
    EXPECT_EQ(right[4], f == 2 ? "1" : "0");
    EXPECT_NEAR(std::stod(left[7]), 300.0, 0.06);
    const double angle = std::stod(left[8]);
    EXPECT_GE(angle, 0.0);
    EXPECT_LE(angle, 90.0);
  }
}

TEST(TrackerDiagnostics, WithoutTheTruthConfigurationTheCueColumnsAreEmpty) {
  Fixture fx;
  fx.seq.truth_hmc.reset();
  const auto rows = parseCsv(diagnosticsCsv(fx.run, fx.seq));
  ASSERT_EQ(rows.size(), 7u);
  EXPECT_EQ(rows[1][15], "");
  EXPECT_NEAR(std::stod(rows[1][9]), 10.0, 0.06);
}

TEST(TrackerDiagnostics, WithoutGroundTruthItIsAUsageError) {
  Fixture fx;
  fx.seq.truth.reset();
  EXPECT_THROW(diagnosticsCsv(fx.run, fx.seq), UsageError);
}

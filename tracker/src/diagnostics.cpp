#include "mmmsim/tracker/diagnostics.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mmmsim/core/error.hpp"

namespace mmmsim::tracker {

std::string diagnosticsCsv(const TrackRun& run, const StereoSequence& seq) {
  if (!seq.truth) throw UsageError("diagnostics need ground truth: " + (seq.dir / "groundtruth" / "points.csv").string() + " is missing");
  const std::vector<TruthFrame>& truth = *seq.truth;
  const PinholeCamera& cam = seq.rig.camera[0];
  const bool have_truth_hmc = seq.truth_hmc && seq.truth_hmc->dof() == kHmcDof;
  const int frames = std::min({static_cast<int>(run.frames.size()), static_cast<int>(truth.size()),
                               have_truth_hmc ? seq.truth_hmc->frameCount() : static_cast<int>(truth.size())});
  std::string csv =
      "frame,side,measured,cut,out_of_view,tip,elbow_end,blob_length_mm,forearm_to_ray_deg,hand_err_x_mm,hand_err_y_mm,"
      "hand_err_depth_mm,elbow_err_x_mm,elbow_err_y_mm,elbow_err_depth_mm,measured_minus_truth_cue_x_mm,"
      "measured_minus_truth_cue_y_mm,measured_minus_truth_cue_depth_mm\n";
  auto inCamera = [&](const Eigen::Vector3d& d_world_m) { return Eigen::Vector3d(1000.0 * (cam.R_cam_world * d_world_m)); };
  for (int f = 0; f < frames; ++f) {
    const FrameResult& r = run.frames[static_cast<size_t>(f)];
    const TruthFrame& t = truth[static_cast<size_t>(f)];
    HmcPose truth_pose;
    if (have_truth_hmc) {
      const Eigen::Matrix<double, kHmcDof, 1> v = seq.truth_hmc->frames.row(f).transpose();
      forwardKinematics(run.geometry, fromHmcFileVector(v), truth_pose);
    }
    for (Side side : kSides) {
      const int e = handEntity(side);
      const Measurement& m = r.measurement;
      const Eigen::Vector3d& hand = t[static_cast<size_t>(side == Side::Left ? TruthPoint::LeftHand : TruthPoint::RightHand)];
      const Eigen::Vector3d& elbow = t[static_cast<size_t>(side == Side::Left ? TruthPoint::LeftElbow : TruthPoint::RightElbow)];
      const Eigen::Vector3d ray = (hand - cam.p_world_centre_m).normalized();
      const Eigen::Vector3d forearm_dir = (hand - elbow).normalized();
      const double angle_deg = std::acos(std::clamp(std::abs(forearm_dir.dot(ray)), 0.0, 1.0)) * 180.0 / std::numbers::pi;
      const Eigen::Vector3d dh = inCamera(r.pose.p_world_hand_m[side] - hand), de = inCamera(r.pose.p_world_elbow_m[side] - elbow);
      std::string cue = ",,";
      if (m.valid[e] && have_truth_hmc) {
        const Eigen::Vector3d dm = inCamera(m.p_world_m[e] - truth_pose.p_world_hand_cue_m[side]);
        cue = fmt::format("{:.1f},{:.1f},{:.1f}", dm.x(), dm.y(), dm.z());
      }
      csv += fmt::format("{},{},{:d},{:d},{:d},{:d},{:d},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f},{:.1f},{}\n", f,
                         side == Side::Left ? "left" : "right", m.valid[e], m.cut[e], m.out_of_view[side], m.tip_valid[side], m.elbow_valid[side],
                         m.valid[e] ? 1000.0 * m.length_m[e] : 0.0, angle_deg, dh.x(), dh.y(), dh.z(), de.x(), de.y(), de.z(), cue);
    }
  }
  return csv;
}

}  // namespace mmmsim::tracker

// Replays an MMM motion and its f2 conversion in MuJoCo and measures per segment how far the two
// models' segment frames are apart (SPEC §6, `mmmsim score`).
#include <cmath>
#include <stdexcept>

#include "mmmsim/converters/armar_correspondence.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/sim/model.hpp"
#include "mmmsim/sim/qpos_map.hpp"
#include "mmmsim/validate/converter_score.hpp"

namespace mmmsim::validate {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

Matrix3d bodyRotation(const mjData* d, int body) {
  Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = d->xmat[9 * body + 3 * r + c];  // MuJoCo stores row-major
  return R;
}
Vector3d bodyPosition(const mjData* d, int body) { return Vector3d(d->xpos[3 * body], d->xpos[3 * body + 1], d->xpos[3 * body + 2]); }

// One replayed model: compiled model, state, layout map.
struct Replay {
  sim::Model model;
  sim::Data data;
  sim::QposMap map;
  std::vector<double> qpos;
  Replay(const models::ModelDescription& d, const LayoutPtr& layout)
      : model(sim::Model::fromDescription(d)), data(model), map(layout, model), qpos(static_cast<size_t>(model.nq()), 0.0) {}
  void set(const double* layout_vector) {
    map.toQpos(layout_vector, qpos.data());
    data.setQpos(qpos.data());
  }
  int body(const std::string& name) const { return model.requireBody(name); }
};

// Arm geometry of one side in one model: body ids of shoulder, elbow and wrist centres.
struct ArmBodies {
  int shoulder, elbow, wrist;
};

double armLength(Replay& r, const ArmBodies& a) {
  std::vector<double> zero(static_cast<size_t>(r.map.size()), 0.0);
  r.set(zero.data());
  const mjData* d = r.data.get();
  return ((bodyPosition(d, a.elbow) - bodyPosition(d, a.shoulder)).norm() + (bodyPosition(d, a.wrist) - bodyPosition(d, a.elbow)).norm()) *
         1000.0;
}

}  // namespace

ConverterScore scoreMmmToArmar(const Motion& mmm, const models::ModelDescription& mmm_model, const models::ModelDescription& armar_model,
                               const ScoreOptions& options) {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name()) throw std::invalid_argument("scoreMmmToArmar: the motion is not in the mmm layout");
  const auto corr = std::make_shared<const converters::ArmarCorrespondence>(armar_model);
  const converters::MmmToArmar f2(corr);
  Replay human(mmm_model, mmmLayout()), robot(armar_model, models::armar3Layout());

  ConverterScore out;
  out.frames = mmm.frameCount();
  out.clamped = options.clamp;
  out.flags.resize(static_cast<size_t>(mmm.frameCount()));
  struct Pair {
    int mmm_body, armar_body;
    Matrix3d R_link_segment;
  };
  std::vector<Pair> pairs;
  for (const converters::SegmentCorrespondence& s : corr->segments()) {
    out.segments.push_back({s.segment, s.mmm_body, s.armar_body, s.exact, {}, {}});  // robot_body = ARMAR-III's
    pairs.push_back({human.body(s.mmm_body), robot.body(s.armar_body), s.R_link_segment});
  }
  const ArmBodies mmm_arm[2] = {{human.body("LS"), human.body("LE"), human.body("LW")}, {human.body("RS"), human.body("RE"), human.body("RW")}};
  const ArmBodies armar_arm[2] = {{robot.body("Shoulder_1_L"), robot.body("Elbow_L"), robot.body("Wrist_1_L")},
                                  {robot.body("Shoulder_1_R"), robot.body("Elbow_R"), robot.body("Wrist_1_R")}};
  for (int side = 0; side < 2; ++side) {
    HandScore h;
    h.side.assign(1, side == 0 ? 'l' : 'r');  // (not `= "l"`: GCC 12 warns -Wrestrict falsely)
    h.mmm_arm_length_mm = armLength(human, mmm_arm[side]);
    h.armar_arm_length_mm = armLength(robot, armar_arm[side]);
    out.hands.push_back(h);
  }
  const int mmm_torso = human.body("BT"), armar_torso = robot.body(corr->segment("torso").armar_body);
  const Matrix3d C_torso = corr->segment("torso").R_link_segment;

  std::vector<double> armar(static_cast<size_t>(converters::kArmarDof)), previous(armar.size());
  for (int f = 0; f < mmm.frameCount(); ++f) {
    converters::F2Flags& flags = out.flags[static_cast<size_t>(f)];
    f2.convert(mmm.frames.row(f).data(), armar.data(), flags, f > 0 ? previous.data() : nullptr);
    previous = armar;  // continuity follows the unclamped conversion, as `mmmsim convert` does
    if (options.clamp && converters::clampToRanges(*corr, armar.data(), flags) > 0) ++out.clamped_frames;
    out.marked_frames += flags.marked();
    human.set(mmm.frames.row(f).data());
    robot.set(armar.data());
    const mjData* dh = human.data.get();
    const mjData* dr = robot.data.get();
    for (size_t k = 0; k < pairs.size(); ++k) {
      const Matrix3d R_mmm = bodyRotation(dh, pairs[k].mmm_body);
      const Matrix3d R_armar = bodyRotation(dr, pairs[k].armar_body) * pairs[k].R_link_segment;
      out.segments[k].error_deg.push_back(rotationDistance(R_mmm, R_armar) * 180.0 / M_PI);
    }
    const Matrix3d R_world_torso_mmm = bodyRotation(dh, mmm_torso);
    const Matrix3d R_world_torso_armar = bodyRotation(dr, armar_torso) * C_torso;
    for (int side = 0; side < 2; ++side) {
      HandScore& h = out.hands[static_cast<size_t>(side)];
      const Vector3d d_mmm = R_world_torso_mmm.transpose() *
                             (bodyPosition(dh, mmm_arm[side].wrist) - bodyPosition(dh, mmm_arm[side].shoulder)) * 1000.0 / h.mmm_arm_length_mm;
      const Vector3d d_armar = R_world_torso_armar.transpose() *
                               (bodyPosition(dr, armar_arm[side].wrist) - bodyPosition(dr, armar_arm[side].shoulder)) * 1000.0 /
                               h.armar_arm_length_mm;
      h.error.push_back((d_mmm - d_armar).norm());
    }
  }
  out.marked_share = out.frames ? static_cast<double>(out.marked_frames) / out.frames : 0.0;
  for (SegmentScore& s : out.segments) s.summary = summarize(s.error_deg);
  for (HandScore& h : out.hands) h.summary = summarize(h.error);
  return out;
}

}  // namespace mmmsim::validate

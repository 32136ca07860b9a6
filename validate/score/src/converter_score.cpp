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

/// Replays both models frame by frame and fills the segment and hand scores.
class SegmentScorer {
 public:
  SegmentScorer(const models::ModelDescription& mmm_model, const models::ModelDescription& armar_model, ConverterScore& out)
      : corr_(armar_model), human_(mmm_model, mmmLayout()), robot_(armar_model, models::armar3Layout()), out_(out) {
    for (const converters::SegmentCorrespondence& s : corr_.segments()) {
      out.segments.push_back({s.segment, s.mmm_body, s.armar_body, s.exact, {}, {}});
      pairs_.push_back({human_.body(s.mmm_body), robot_.body(s.armar_body), s.R_link_segment});
    }
    mmm_arm_[0] = {human_.body("LS"), human_.body("LE"), human_.body("LW")};
    mmm_arm_[1] = {human_.body("RS"), human_.body("RE"), human_.body("RW")};
    armar_arm_[0] = {robot_.body("Shoulder_1_L"), robot_.body("Elbow_L"), robot_.body("Wrist_1_L")};
    armar_arm_[1] = {robot_.body("Shoulder_1_R"), robot_.body("Elbow_R"), robot_.body("Wrist_1_R")};
    for (int side = 0; side < 2; ++side) {
      HandScore h;
      h.side.assign(1, side == 0 ? 'l' : 'r');  // (not `= "l"`: GCC 12 warns -Wrestrict falsely)
      h.mmm_arm_length_mm = armLength(human_, mmm_arm_[side]);
      h.armar_arm_length_mm = armLength(robot_, armar_arm_[side]);
      out.hands.push_back(h);
    }
    mmm_torso_ = human_.body("BT");
    armar_torso_ = robot_.body(corr_.segment("torso").armar_body);
    C_torso_ = corr_.segment("torso").R_link_segment;
  }
  const converters::ArmarCorrespondence& correspondence() const { return corr_; }

  /// One frame: the MMM row (mmmLayout) and the ARMAR-III row (armar3Layout).
  void add(const double* mmm_row, const double* armar_row) {
    human_.set(mmm_row);
    robot_.set(armar_row);
    const mjData* dh = human_.data.get();
    const mjData* dr = robot_.data.get();
    for (size_t k = 0; k < pairs_.size(); ++k) {
      const Matrix3d R_mmm = bodyRotation(dh, pairs_[k].mmm_body);
      const Matrix3d R_armar = bodyRotation(dr, pairs_[k].armar_body) * pairs_[k].R_link_segment;
      out_.segments[k].error_deg.push_back(rotationDistance(R_mmm, R_armar) * 180.0 / M_PI);
    }
    const Matrix3d R_world_torso_mmm = bodyRotation(dh, mmm_torso_);
    const Matrix3d R_world_torso_armar = bodyRotation(dr, armar_torso_) * C_torso_;
    for (int side = 0; side < 2; ++side) {
      HandScore& h = out_.hands[static_cast<size_t>(side)];
      const Vector3d d_mmm = R_world_torso_mmm.transpose() *
                             (bodyPosition(dh, mmm_arm_[side].wrist) - bodyPosition(dh, mmm_arm_[side].shoulder)) * 1000.0 / h.mmm_arm_length_mm;
      const Vector3d d_armar = R_world_torso_armar.transpose() *
                               (bodyPosition(dr, armar_arm_[side].wrist) - bodyPosition(dr, armar_arm_[side].shoulder)) * 1000.0 /
                               h.armar_arm_length_mm;
      h.error.push_back((d_mmm - d_armar).norm());
    }
  }

  void summarizeAll() {
    for (SegmentScore& s : out_.segments) s.summary = summarize(s.error_deg);
    for (HandScore& h : out_.hands) h.summary = summarize(h.error);
  }

 private:
  struct Pair {
    int mmm_body, armar_body;
    Matrix3d R_link_segment;
  };
  converters::ArmarCorrespondence corr_;
  Replay human_, robot_;
  ConverterScore& out_;
  std::vector<Pair> pairs_;
  ArmBodies mmm_arm_[2]{}, armar_arm_[2]{};
  int mmm_torso_ = -1, armar_torso_ = -1;
  Matrix3d C_torso_ = Matrix3d::Identity();
};

void requireMmm(const Motion& mmm, const char* who) {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name()) throw std::invalid_argument(std::string(who) + ": the motion is not in the mmm layout");
}

}  // namespace

ConverterScore scoreMmmToArmar(const Motion& mmm, const models::ModelDescription& mmm_model, const models::ModelDescription& armar_model,
                               const ScoreOptions& options) {
  requireMmm(mmm, "scoreMmmToArmar");
  ConverterScore out;
  out.frames = mmm.frameCount();
  out.clamped = options.clamp;
  out.flags.resize(static_cast<size_t>(mmm.frameCount()));
  SegmentScorer scorer(mmm_model, armar_model, out);
  const auto corr = std::make_shared<const converters::ArmarCorrespondence>(scorer.correspondence());
  const converters::MmmToArmar f2(corr);
  std::vector<double> armar(static_cast<size_t>(converters::kArmarDof)), previous(armar.size());
  for (int f = 0; f < mmm.frameCount(); ++f) {
    converters::F2Flags& flags = out.flags[static_cast<size_t>(f)];
    f2.convert(mmm.frames.row(f).data(), armar.data(), flags, f > 0 ? previous.data() : nullptr);
    previous = armar;  // continuity follows the unclamped conversion, as `mmmsim convert` does
    if (options.clamp && converters::clampToRanges(*corr, armar.data(), flags) > 0) ++out.clamped_frames;
    out.marked_frames += flags.marked();
    scorer.add(mmm.frames.row(f).data(), armar.data());
  }
  out.marked_share = out.frames ? static_cast<double>(out.marked_frames) / out.frames : 0.0;
  scorer.summarizeAll();
  return out;
}

ConverterScore scoreArmarMotion(const Motion& mmm, const Motion& armar, const models::ModelDescription& mmm_model,
                                const models::ModelDescription& armar_model) {
  requireMmm(mmm, "scoreArmarMotion");
  if (!armar.layout || armar.layout->name() != models::armar3Layout()->name() || armar.dof() != models::armar3Layout()->dof())
    throw std::invalid_argument("scoreArmarMotion: the robot motion is not in the armar3 layout");
  if (armar.frameCount() != mmm.frameCount()) throw std::invalid_argument("scoreArmarMotion: different frame counts");
  ConverterScore out;
  out.frames = mmm.frameCount();
  out.flags.resize(static_cast<size_t>(mmm.frameCount()));
  SegmentScorer scorer(mmm_model, armar_model, out);
  for (int f = 0; f < mmm.frameCount(); ++f) scorer.add(mmm.frames.row(f).data(), armar.frames.row(f).data());
  scorer.summarizeAll();
  return out;
}

}  // namespace mmmsim::validate

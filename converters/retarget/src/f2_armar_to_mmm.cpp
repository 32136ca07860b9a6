// The inverse of f2: ARMAR-III → MMM (see f2_armar.hpp for the rules).
#include <cmath>
#include <stdexcept>

#include "mmm_offsets.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/layout_ranges.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/forward_kinematics.hpp"

namespace mmmsim::converters {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

// Writes the X'Z'Y' solution of R for the MMM joint at `at`, chosen by its limits and continuity.
void decomposeInto(const Matrix3d& R, const std::vector<AngleRange>& ranges, int at, const double* previous, double* mmm) {
  std::array<Vector3d, 2> candidates = decomposeEuler(kXZY, R).solution;
  const std::array<AngleRange, 3> r{ranges[static_cast<size_t>(at)], ranges[static_cast<size_t>(at + 1)], ranges[static_cast<size_t>(at + 2)]};
  Vector3d prev;
  if (previous) prev = Vector3d(previous[at], previous[at + 1], previous[at + 2]);
  const BranchChoice choice = chooseBranch<3>(candidates, r, previous ? &prev : nullptr);
  for (int k = 0; k < 3; ++k) mmm[at + k] = candidates[choice.index][k];
}

double standingRootHeight_mm(const models::ModelDescription& mmm) {
  // The root is at hip-joint height above the floor: the sole lies that far below it at zero.
  const std::vector<models::Pose> poses = models::forwardKinematics(mmm, Eigen::VectorXd::Zero(mmm.dof()));
  return -models::siteWorldPosition(mmm, poses, "score_LSole").z() * 1000.0;
}

}  // namespace

ArmarToMmm::ArmarToMmm(const models::ModelDescription& armar3, const models::ModelDescription& mmm)
    : ArmarToMmm(std::make_shared<const ArmarCorrespondence>(armar3), mmm) {}

ArmarToMmm::ArmarToMmm(std::shared_ptr<const ArmarCorrespondence> c, const models::ModelDescription& mmm)
    : c_(std::move(c)), mmm_ranges_(layoutRanges(*mmmLayout(), mmm)), root_height_mm_(standingRootHeight_mm(mmm)) {
  if (!c_) throw std::invalid_argument("ArmarToMmm: no correspondence");
}

void ArmarToMmm::convert(const double* armar, double* mmm, const double* previous) const {
  const ArmarCorrespondence& c = *c_;
  const detail::MmmOffsets& o = detail::mmmOffsets();
  for (int i = 0; i < mmmLayout()->dof(); ++i) mmm[i] = 0.0;
  auto group = [&](const ArmarGroup& g) {
    return Vector3d(armar[g.armar_index[0]], armar[g.armar_index[1]], armar[g.armar_index[2]]);
  };

  // Root: heading = platform yaw (the X'Z'Y' z angle), the hip centre's ground position, standing height.
  const double yaw = armar[c.platformYaw()];
  const double cy = std::cos(yaw), sy = std::sin(yaw);
  const Eigen::Vector2d& h = c.hipOffsetXY_mm();
  mmm[o.t + 0] = armar[c.platformX()] + cy * h.x() - sy * h.y();
  mmm[o.t + 1] = armar[c.platformY()] + sy * h.x() + cy * h.y();
  mmm[o.t + 2] = root_height_mm_;
  mmm[o.rt + 1] = yaw;

  // Pelvis and vt6 share the hip rotation equally: R_P = R_VT6 = (R_platform_torso·C_torso)^½.
  const Eigen::AngleAxisd hip(c.hip().chain.compose(group(c.hip())));
  const Matrix3d half = Eigen::AngleAxisd(0.5 * hip.angle(), hip.axis()).toRotationMatrix();
  decomposeInto(half, mmm_ranges_, o.p, previous, mmm);
  decomposeInto(half, mmm_ranges_, o.vt6, previous, mmm);

  // Shoulders: the whole rotation in S, SC = 0.
  for (int side = 0; side < 2; ++side) decomposeInto(c.shoulder(side).chain.compose(group(c.shoulder(side))), mmm_ranges_, o.s(side), previous, mmm);

  // Neck: VC7 = the lower neck, SB = (Head_Tilt, 0, 0).
  decomposeInto(c.neck().chain.compose(group(c.neck())), mmm_ranges_, o.vc7, previous, mmm);
  mmm[c.headTilt().mmm_index] = c.headTilt().toMmm(armar[c.headTilt().armar_index]);

  // Elbows and wrists.
  for (int side = 0; side < 2; ++side)
    for (const auto* maps : {&c.elbow(side), &c.wrist(side)})
      for (const AngleMap& m : *maps) {
        const double q = wrapAngle(m.toMmm(armar[m.armar_index]));
        mmm[m.mmm_index] = bestRepresentative(q, mmm_ranges_[static_cast<size_t>(m.mmm_index)], previous ? previous[m.mmm_index] : 0.0);
      }
}

Motion ArmarToMmm::convert(const Motion& armar) const {
  if (!armar.layout || armar.layout->name() != models::armar3Layout()->name() || armar.dof() != kArmarDof)
    throw std::invalid_argument("ArmarToMmm: the motion is not in the armar3 layout");
  Motion out(mmmLayout(), armar.frameCount());
  out.timestamps_ms = armar.timestamps_ms;
  for (int i = 0; i < armar.frameCount(); ++i)
    convert(armar.frames.row(i).data(), out.frames.row(i).data(), i > 0 ? out.frames.row(i - 1).data() : nullptr);
  return out;
}

}  // namespace mmmsim::converters

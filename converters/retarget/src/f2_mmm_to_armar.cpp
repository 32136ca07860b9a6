// f2: MMM → ARMAR-III, one frame at a time, allocation-free (see f2_armar.hpp for the rules).
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "mmm_offsets.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/vector_math.hpp"
#include "mmmsim/core/rotation.hpp"
#include "mmmsim/models/armar3_model.hpp"

namespace mmmsim::converters {
namespace {

using Eigen::Matrix3d;

// Below this the root's heading is undefined (R_root is a half turn about a horizontal axis).
constexpr double kHeadingUndefined = 1e-12;

// Picks one three-axis group's solution (angles from the frame's atan2 batch) and writes it.
void chooseGroupSolution(const ArmarGroup& g, const ThreeAxisSinCos& sc, const double* q6, const Matrix3d& target, double* armar,
                         const double* previous, F2Flags& flags, int bit) {
  const ThreeAxisSolutions s = g.chain.fromAngles(sc, q6, target);
  std::array<Eigen::Vector3d, 2> candidates = s.q;
  Eigen::Vector3d prev;
  if (previous)
    for (int k = 0; k < 3; ++k) prev[k] = previous[g.armar_index[static_cast<size_t>(k)]];
  const BranchChoice choice = chooseBranch<3>(candidates, g.ranges, previous ? &prev : nullptr);
  for (int k = 0; k < 3; ++k) armar[g.armar_index[static_cast<size_t>(k)]] = candidates[choice.index][k];
  if (choice.other_in_limits && !s.singular) flags.ambiguous |= static_cast<uint8_t>(1u << bit);
  if (s.singular) flags.singular |= static_cast<uint8_t>(1u << bit);
}

// One MMM angle → one ARMAR joint through an affine map, in the joint's range if possible.
void mapAngle(const AngleMap& m, const std::vector<AngleRange>& ranges, const double* mmm, double* armar, const double* previous) {
  double q = m.toArmar(mmm[m.mmm_index]);
  if (q > M_PI || q < -M_PI) q = wrapAngle(q);  // std::remainder only when needed
  armar[m.armar_index] = bestRepresentative(q, ranges[static_cast<size_t>(m.armar_index)], previous ? previous[m.armar_index] : 0.0);
}

}  // namespace

MmmToArmar::MmmToArmar(const models::ModelDescription& armar3) : c_(std::make_shared<const ArmarCorrespondence>(armar3)) {}
MmmToArmar::MmmToArmar(std::shared_ptr<const ArmarCorrespondence> c) : c_(std::move(c)) {
  if (!c_) throw std::invalid_argument("MmmToArmar: no correspondence");
}

void MmmToArmar::convert(const double* mmm, double* armar, F2Flags& flags, const double* previous) const {
  const ArmarCorrespondence& c = *c_;
  const detail::MmmOffsets& o = detail::mmmOffsets();
  flags = F2Flags{};
  for (int q : c.undrivenJoints()) armar[q] = 0.0;  // the eyes (case 2); every other joint is written below

  // Every sine and cosine of the frame in one batch: the X'Z'Y' angles of the nine segments used.
  enum Segment { kRoot, kPelvis, kVt6, kScL, kSL, kScR, kSR, kVc7, kSb, kSegments };
  const int offset[kSegments] = {o.rt, o.p, o.vt6, o.sc(0), o.s(0), o.sc(1), o.s(1), o.vc7, o.sb};
  double angle[3 * kSegments], sn[3 * kSegments], cs[3 * kSegments];
  for (int k = 0; k < kSegments; ++k)
    for (int i = 0; i < 3; ++i) angle[3 * k + i] = mmm[offset[k] + i];
  sinCosBatch(angle, sn, cs, 3 * kSegments);
  auto R = [&](Segment k) { return composeXZY(sn + 3 * k, cs + 3 * k); };

  // Platform heading: the twist of R_root about world z, ψ = atan2(R10 − R01, R00 + R11).
  const Matrix3d R_world_root = R(kRoot);
  const double ys = R_world_root(1, 0) - R_world_root(0, 1), yc = R_world_root(0, 0) + R_world_root(1, 1);
  const double yh = std::sqrt(ys * ys + yc * yc);
  double cos_yaw, sin_yaw;
  const bool heading_defined = yh >= kHeadingUndefined;
  if (heading_defined) {
    cos_yaw = yc / yh;
    sin_yaw = ys / yh;
  } else {
    flags.heading_undefined = true;
    ::sincos(previous ? previous[c.platformYaw()] : 0.0, &sin_yaw, &cos_yaw);
  }

  // The three-axis targets. Hip: the torso relative to the platform (root tilt, pelvis and vt6
  // merged). Shoulders: sternoclavicular ∘ shoulder (the seed's merge). Neck: Head_Tilt copies
  // the skullbase flexion α, so Neck 1–3 take R_VC7·R_SB·Rx(α)ᵀ.
  enum Group { kHip, kShoulderL, kShoulderR, kNeck, kGroups };
  const ArmarGroup* group[kGroups] = {&c.hip(), &c.shoulder(0), &c.shoulder(1), &c.neck()};
  const int bit[kGroups] = {kGroupHip, kGroupShoulderL, kGroupShoulderR, kGroupNeck};
  Matrix3d Rx_back;  // Rx(−α_SB)
  Rx_back << 1, 0, 0, 0, cs[3 * kSb], sn[3 * kSb], 0, -sn[3 * kSb], cs[3 * kSb];
  const Matrix3d target[kGroups] = {RzFromCosSin(cos_yaw, sin_yaw).transpose() * R_world_root * R(kPelvis) * R(kVt6),
                                    R(kScL) * R(kSL), R(kScR) * R(kSR), R(kVc7) * R(kSb) * Rx_back};

  // Every arc tangent of the frame in one batch: six per group, then the heading.
  ThreeAxisSinCos sc[kGroups];
  double ay[6 * kGroups + 1], ax[6 * kGroups + 1], q[6 * kGroups + 1];
  for (int g = 0; g < kGroups; ++g) {
    sc[g] = group[g]->chain.solveSinCos(target[g]);
    for (int b = 0; b < 2; ++b)
      for (int k = 0; k < 3; ++k) ay[6 * g + 3 * b + k] = sc[g].s[b][k], ax[6 * g + 3 * b + k] = sc[g].c[b][k];
  }
  ay[6 * kGroups] = ys;
  ax[6 * kGroups] = yc;
  atan2Batch(ay, ax, q, 6 * kGroups + 1);

  // Platform: yaw unwrapped against the previous frame, or (first frame) against the MMM root's
  // own heading angle; the hip centre stands over the MMM root.
  const double yaw = heading_defined ? q[6 * kGroups] : (previous ? previous[c.platformYaw()] : 0.0);
  armar[c.platformYaw()] = bestRepresentative(yaw, c.platformYawRange(), previous ? previous[c.platformYaw()] : mmm[o.rt + 1]);
  const Eigen::Vector2d& h = c.hipOffsetXY_mm();
  armar[c.platformX()] = mmm[o.t + 0] - (cos_yaw * h.x() - sin_yaw * h.y());
  armar[c.platformY()] = mmm[o.t + 1] - (sin_yaw * h.x() + cos_yaw * h.y());

  for (int g = 0; g < kGroups; ++g) chooseGroupSolution(*group[g], sc[g], q + 6 * g, target[g], armar, previous, flags, bit[g]);
  mapAngle(c.headTilt(), c.ranges(), mmm, armar, previous);

  // Elbows and wrists: exact affine maps.
  for (int side = 0; side < 2; ++side) {
    for (const AngleMap& m : c.elbow(side)) mapAngle(m, c.ranges(), mmm, armar, previous);
    for (const AngleMap& m : c.wrist(side)) mapAngle(m, c.ranges(), mmm, armar, previous);
  }

  // Limits.
  const std::vector<AngleRange>& r = c.ranges();
  for (int i = 0; i < kArmarDof; ++i) {
    const double v = rangeViolation(armar[i], r[static_cast<size_t>(i)]);
    if (v > 0) {
      flags.out_of_limits |= 1u << i;
      if (v > flags.max_violation_rad) flags.max_violation_rad = v;
    }
  }
}

Motion MmmToArmar::convert(const Motion& mmm, const FrameVisitor& visit) const {
  if (!mmm.layout || mmm.layout->name() != mmmLayout()->name() || mmm.dof() != mmmLayout()->dof())
    throw std::invalid_argument("MmmToArmar: the motion is not in the mmm layout");
  Motion out(models::armar3Layout(), mmm.frameCount());
  out.timestamps_ms = mmm.timestamps_ms;
  double previous[kArmarDof];  // as converted: the visitor may change the row (clamping)
  F2Flags f;
  for (int i = 0; i < mmm.frameCount(); ++i) {
    double* row = out.frames.row(i).data();
    convert(mmm.frames.row(i).data(), row, f, i > 0 ? previous : nullptr);
    std::copy(row, row + kArmarDof, previous);
    if (visit) visit(i, row, f);
  }
  return out;
}

Motion MmmToArmar::convert(const Motion& mmm, std::vector<F2Flags>* flags) const {
  if (flags) flags->assign(static_cast<size_t>(mmm.frameCount()), F2Flags{});
  if (!flags) return convert(mmm, FrameVisitor());
  return convert(mmm, [flags](int frame, double*, F2Flags& f) { (*flags)[static_cast<size_t>(frame)] = f; });
}

int clampToRanges(const ArmarCorrespondence& c, double* armar, F2Flags& flags, std::vector<Clamp>* clamps) {
  int n = 0;
  const std::vector<AngleRange>& r = c.ranges();
  for (int i = 0; i < c.dof(); ++i) {
    const AngleRange& range = r[static_cast<size_t>(i)];
    if (rangeViolation(armar[i], range) <= 0) continue;
    const double limit = armar[i] < range.lo ? range.lo : range.hi;
    if (clamps) clamps->push_back({i, armar[i], limit});
    armar[i] = limit;
    flags.clamped |= 1u << i;
    ++n;
  }
  return n;
}

}  // namespace mmmsim::converters

#include "mmmsim/converters/f1_hmc.hpp"

#include <stdexcept>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::converters {
namespace {

// Offsets of the joints in both layouts, looked up once by name.
struct Offsets {
  int hmc_t, hmc_bt, hmc_ls, hmc_le, hmc_rs, hmc_re;
  int mmm_t, mmm_rt, mmm_p, mmm_vt6, mmm_lsc, mmm_ls, mmm_le, mmm_rsc, mmm_rs, mmm_re;
};

const Offsets& offsets() {
  static const Offsets o = [] {
    const JointLayout& h = *hmcLayout();
    const JointLayout& m = *mmmLayout();
    return Offsets{h.at("tBT").offset, h.at("BT").offset,  h.at("LS").offset,  h.at("LE").offset,
                   h.at("RS").offset,  h.at("RE").offset,  m.at("tRT").offset, m.at("RT").offset,
                   m.at("P").offset,   m.at("VT6").offset, m.at("LSC").offset, m.at("LS").offset,
                   m.at("LE").offset,  m.at("RSC").offset, m.at("RS").offset,  m.at("RE").offset};
  }();
  return o;
}

Eigen::Vector3d vec3(const double* p) { return Eigen::Vector3d(p[0], p[1], p[2]); }
Eigen::Matrix3d xzy(const double* p) { return composeEuler(kXZY, vec3(p)); }

// Decomposes R in X'Z'Y' and writes the chosen solution to out[0..2].
void decomposeInto(const Eigen::Matrix3d& R, const HmcRanges& ranges, int at, const double* previous, double* out) {
  const EulerSolutions s = decomposeEuler(kXZY, R);
  std::array<Eigen::Vector3d, 2> candidates = s.solution;
  const std::array<AngleRange, 3> r{ranges[at], ranges[at + 1], ranges[at + 2]};
  Eigen::Vector3d prev;
  if (previous) prev = vec3(previous + at);
  const BranchChoice choice = chooseBranch<3>(candidates, r, previous ? &prev : nullptr);
  for (int k = 0; k < 3; ++k) out[at + k] = candidates[choice.index][k];
}

}  // namespace

void hmcToMmm(const double* hmc, double* mmm) {
  const Offsets& o = offsets();
  for (int i = 0; i < kMmmDof; ++i) mmm[i] = 0.0;
  for (int k = 0; k < 3; ++k) {
    mmm[o.mmm_t + k] = hmc[o.hmc_t + k];
    mmm[o.mmm_rt + k] = hmc[o.hmc_bt + k];
    mmm[o.mmm_ls + k] = hmc[o.hmc_ls + k];
    mmm[o.mmm_rs + k] = hmc[o.hmc_rs + k];
  }
  mmm[o.mmm_le] = hmc[o.hmc_le];  // scalar HMC elbow → MMM elbow α; β stays 0
  mmm[o.mmm_re] = hmc[o.hmc_re];
}

Motion hmcToMmm(const Motion& hmc) {
  if (!hmc.layout || hmc.layout->dof() != kHmcDof || hmc.layout->name() != hmcLayout()->name())
    throw std::invalid_argument("hmcToMmm: the motion is not in the hmc layout");
  Motion out(mmmLayout(), hmc.frameCount());
  out.timestamps_ms = hmc.timestamps_ms;
  for (int f = 0; f < hmc.frameCount(); ++f) hmcToMmm(hmc.frames.row(f).data(), out.frames.row(f).data());
  return out;
}

void mmmToHmc(const double* mmm, double* hmc, const HmcRanges& ranges, const double* previous_hmc) {
  const Offsets& o = offsets();
  for (int k = 0; k < 3; ++k) hmc[o.hmc_t + k] = mmm[o.mmm_t + k];
  const Eigen::Matrix3d R_world_torso = xzy(mmm + o.mmm_rt) * xzy(mmm + o.mmm_p) * xzy(mmm + o.mmm_vt6);
  decomposeInto(R_world_torso, ranges, o.hmc_bt, previous_hmc, hmc);
  decomposeInto(xzy(mmm + o.mmm_lsc) * xzy(mmm + o.mmm_ls), ranges, o.hmc_ls, previous_hmc, hmc);
  decomposeInto(xzy(mmm + o.mmm_rsc) * xzy(mmm + o.mmm_rs), ranges, o.hmc_rs, previous_hmc, hmc);
  hmc[o.hmc_le] = mmm[o.mmm_le];
  hmc[o.hmc_re] = mmm[o.mmm_re];
}

Motion mmmToHmc(const Motion& mmm, const HmcRanges& ranges) {
  if (!mmm.layout || mmm.layout->dof() != kMmmDof || mmm.layout->name() != mmmLayout()->name())
    throw std::invalid_argument("mmmToHmc: the motion is not in the mmm layout");
  Motion out(hmcLayout(), mmm.frameCount());
  out.timestamps_ms = mmm.timestamps_ms;
  for (int f = 0; f < mmm.frameCount(); ++f)
    mmmToHmc(mmm.frames.row(f).data(), out.frames.row(f).data(), ranges, f > 0 ? out.frames.row(f - 1).data() : nullptr);
  return out;
}

}  // namespace mmmsim::converters

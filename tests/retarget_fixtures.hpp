#pragma once
// Models and configurations shared by the f2 tests, the converter-score test and bench_f2.
#include <cmath>
#include <random>

#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"

namespace mmmsim::test {

// Kinematics only: no allowed-collision sampling (it is slow and f2/f3 do not need it).
inline models::ModelDescription kinematicArmar3() {
  models::Armar3Params p;
  p.allowed_collisions = false;
  return models::buildArmar3(p);
}
inline models::ModelDescription kinematicMmm() {
  models::MmmParams p;
  p.allowed_collisions = false;
  return models::buildMmm(p);
}

/// A uniformly random in-limit ARMAR-III configuration (file units: mm, rad); joints without a
/// range get ±2 m, joints f2 does not drive (the eyes) are 0.
inline Eigen::Matrix<double, converters::kArmarDof, 1> randomInLimitArmar(std::mt19937_64& rng,
                                                                          const converters::ArmarCorrespondence& c) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Eigen::Matrix<double, converters::kArmarDof, 1> q;
  for (int i = 0; i < converters::kArmarDof; ++i) {
    const converters::AngleRange& r = c.ranges()[static_cast<size_t>(i)];
    q[i] = std::isfinite(r.lo) ? r.lo + (r.hi - r.lo) * u(rng) : 4000.0 * (u(rng) - 0.5);
  }
  for (int i : c.undrivenJoints()) q[i] = 0;
  return q;
}

}  // namespace mmmsim::test

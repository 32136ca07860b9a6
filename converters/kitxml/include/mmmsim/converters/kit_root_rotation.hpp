#pragma once
// The root-rotation convention of KIT's legacy MMM XML, and the choice among equivalent Euler
// angle triples.
//
// KIT's RootRotation (r, p, y) is Simox's roll-pitch-yaw (MathTools::rpy2eigen4f):
//   R_world_root = Rz(y)·Ry(p)·Rx(r)   (rotations about the fixed world x, then y, then z),
// the intrinsic Z'Y'X' sequence with angles (y, p, r). The MMM's root uses X'Z'Y' like every MMM
// joint (SPEC §1), so the reader re-decomposes. Evidence (tests/test_kitxml_root.cpp):
// kitml_00001 read this way stands upright (pelvis z axis within ~6° of world z in every
// frame); reading the three numbers directly as X'Z'Y' angles would lay the subject on its side
// (~94°, the yaw of 1.64 rad turned into a tilt).
#include <Eigen/Core>

#include "mmmsim/core/rotation.hpp"

namespace mmmsim::converters {

/// R_world_root of a KIT RootRotation triple (r, p, y) in radians.
Eigen::Matrix3d kitRootRotationMatrix(const Eigen::Vector3d& rpy_rad);

/// The MMM root angles (α, β, γ) of X'Z'Y' for a KIT RootRotation. `hint_xzy_rad` (e.g. the
/// previous frame, or zero) picks the equivalent triple nearest to it, each angle unwrapped by
/// whole turns towards the hint, so a turning subject gives continuous angles.
Eigen::Vector3d mmmRootAnglesFromKit(const Eigen::Vector3d& rpy_rad, const Eigen::Vector3d& hint_xzy_rad);

/// The KIT RootRotation (r, p, y) for MMM root angles (X'Z'Y'), nearest to `hint_rpy_rad`.
Eigen::Vector3d kitRootRotationFromMmm(const Eigen::Vector3d& xzy_rad, const Eigen::Vector3d& hint_rpy_rad);

/// Of the two angle triples that give R in `sequence`, the one nearest to `hint_rad`
/// (sum of squared angle differences), each angle moved by whole turns to lie within π of its
/// hint. At gimbal lock the split between first and last angle is taken from the hint.
Eigen::Vector3d nearestEulerAngles(const EulerSequence& sequence, const Eigen::Matrix3d& R,
                                   const Eigen::Vector3d& hint_rad);

}  // namespace mmmsim::converters

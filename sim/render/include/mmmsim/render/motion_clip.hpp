#pragma once
// Real captured motion in a stereo scene: a time window of a capture, played at a speed, with its
// root path moved into the subject's own frame and scaled to the rendered subject's height.
#include "mmmsim/core/motion.hpp"

namespace mmmsim::render {

/// The frames with start_ms ≤ t − t₀ ≤ end_ms (t₀ = the first timestamp; end_ms < 0 = to the end),
/// timestamps restarted at 0 and divided by `speed` (2 = twice as fast). Throws
/// std::invalid_argument for an empty window or speed ≤ 0.
Motion clipMotion(const Motion& mmm, double start_ms, double end_ms, double speed);

/// Heading of an MMM root orientation (X'Z'Y' angles, rad): the rotation about world +z of the
/// body's forward axis (+y at zero angles) — 0 = facing +y.
double rootHeadingRad(double rx, double ry, double rz);

/// The circular mean of rootHeadingRad over every frame.
double meanRootHeadingRad(const Motion& mmm);

/// The capture moved so that its root path is centred on the subject frame's origin (the mean
/// horizontal root position over all frames above (0, 0), heights kept) and its mean heading faces
/// +y; then every root position multiplied by `height_scale` (rendered subject height / captured
/// subject height; the joint angles do not depend on height). Means rather than the first frame:
/// a clip that starts turned away (CMU 131_01 turns 90° before it walks) still faces the camera
/// and stays around the place the scene puts the subject.
Motion recentreMmmMotion(const Motion& mmm, double height_scale);

}  // namespace mmmsim::render

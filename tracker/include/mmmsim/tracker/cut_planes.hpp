#pragma once
// Hand blobs cut by an image border. Their centroid is the centroid of the part in view, not of
// the whole skin region, so the distance cue must compare it with the model's skin that is in view:
// the hand region's interval along the forearm axis, clipped by the planes of the borders that cut
// the blob (in both images, and the common-view crop lines), has a middle that moves exactly as the
// measured centroid does.
#include <Eigen/Core>
#include <array>

#include "mmmsim/tracker/hmc_body.hpp"
#include "mmmsim/tracker/skin_blobs.hpp"
#include "mmmsim/tracker/stereo_camera.hpp"

namespace mmmsim::tracker {

/// Appends to `planes` (from index `count`, at most planes.size()) the border planes of `cam` that
/// cut `blob`: the image borders its box comes within `border_px` of, and its view_x_lo/view_x_hi
/// crop columns. A plane (n, c) has n·p + c ≥ 0 on the visible side (world, m). Returns the new count;
/// `column` (if given) is set when a side border or crop column cuts the blob.
int appendCutPlanes(const Blob& blob, const PinholeCamera& cam, int border_px, std::array<Eigen::Vector4d, 8>& planes, int count,
                    bool* column = nullptr);

/// Offset (world, m) from the hand cue point to the middle of the visible part of the skin interval
/// [skin_lo_m, skin_hi_m] of forearm `side` given the planes; zero with no planes. When nothing of it
/// is visible the interval collapses to its end nearest the view.
Eigen::Vector3d visibleSkinOffset(const HmcGeometry& geometry, const HmcPose& pose, Side side, const Eigen::Vector4d* planes, int count);

}  // namespace mmmsim::tracker

#pragma once
// Blobs cut by a side border of one image. On a rectified rig the other camera sees the object
// shifted by its disparity, so it sees more (or less) of it: the two blobs differ in size and
// shape and their centroids are not images of one point. A hand at the border then failed the
// stereo match (area ratio) or was triangulated far off in depth. Here the partner blob is cropped
// to the part that both cameras see, the cut is the same 3D plane in both, and the two centroids
// agree again.
#include <vector>

#include "mmmsim/tracker/skin_blobs.hpp"

namespace mmmsim::tracker {

struct CommonViewOptions {
  int border_px = 2;               ///< a blob this close to a side border is cut by it
  double min_depth_m = 0.5, max_depth_m = 8.0;  ///< disparity range of the partner search
};

/// For a rectified rig only (isRectified; otherwise nothing happens). A left blob at the right
/// border: its partner is the right blob on overlapping rows whose left edge lies a plausible
/// disparity d to the left of the blob's own (the uncut edges); the partner is cropped to the
/// columns ≤ W − 1 − d. A right blob at the left border likewise crops its left partner to the
/// columns ≥ d (right edges). Cropped blobs get their area, centroid, box and axes recomputed from
/// `labels_*` over the kept columns; both blobs of such a pair are marked `cut`.
void cropToCommonView(const StereoRig& rig, std::vector<Blob>& left, std::vector<Blob>& right, const cv::Mat& labels_left,
                      const cv::Mat& labels_right, const CommonViewOptions& options = {});

/// Recomputes area, centroid, box and axes of `blob` from its pixels in `labels` within the
/// columns view_x_lo…view_x_hi. False (blob unchanged) when no pixel remains.
bool remeasureBlobShape(Blob& blob, const cv::Mat& labels);

}  // namespace mmmsim::tracker

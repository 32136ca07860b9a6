#pragma once
// The forearm-end measurements for short sleeves. The skin region of a bare arm is forearm and
// hand; its centroid lies mid-forearm, and a forearm pointing towards the camera and one pointing
// away put that point in the same place (the elbow swings to match). The region's two ends tell
// them apart: their depths differ between the two by twice the forearm's depth extent.
// Per image, along the region's major axis (the end nearer the predicted elbow is the proximal one):
//   - the distal cap: the last `cap_fraction` of the region's length (about the hand; the model
//     point HmcGeometry::p_forearm_hand_tip_cue_m); only when neither end touches the image border;
//   - the proximal cap: the pixels within one region width of the proximal end (the bare forearm
//     just below the sleeve; the model point HmcGeometry::p_forearm_elbow_cue_m); only when that
//     end does not touch the border (a hand cut off by the border still gives it).
// The cap centroids of the two images are triangulated.
#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "mmmsim/tracker/skin_blobs.hpp"

namespace mmmsim::tracker {

struct HandTipOptions {
  double cap_fraction = 0.4;     ///< HmcGeometry::kTipCapFraction
  double min_elongation = 2.5;   ///< length/width below this: the axis (a foreshortened forearm) is not used
  double min_length_px = 12;     ///< shorter regions are not used
  int border_px = 2;             ///< an end with a pixel this close to the image border is cut off: not used
  /// The end nearer the elbow must be at least this share of the region's length nearer than the other.
  double min_end_contrast = 0.2;
  double max_epipolar_px = 3.0;  ///< the two cap centroids must agree this well
  double max_from_centroid_m = 0.3;  ///< and lie this close to the region's centroid
};

/// Cap centroids (px) of one image's blob; the flags say which are valid.
struct ForearmEndsPx {
  bool distal = false, proximal = false;
  Eigen::Vector2d p_distal_px = Eigen::Vector2d::Zero(), p_proximal_px = Eigen::Vector2d::Zero();
};

/// The caps of `blob` (pixels of label blob.label in `labels`); the proximal end is the one nearer
/// `p_px_elbow`. Nothing is valid when the blob is not elongated enough or its ends are about as
/// far from the elbow.
ForearmEndsPx forearmEndsPx(const Blob& blob, const cv::Mat& labels, const Eigen::Vector2d& p_px_elbow, const HandTipOptions& options);

/// The triangulated caps of one stereo blob (world, m) given the predicted elbow (world).
struct ForearmEnds {
  bool distal = false, proximal = false;
  Eigen::Vector3d p_world_distal_m = Eigen::Vector3d::Zero(), p_world_proximal_m = Eigen::Vector3d::Zero();
};
ForearmEnds measureForearmEnds(const StereoRig& rig, const StereoBlob& blob, const cv::Mat& labels_left, const cv::Mat& labels_right,
                               const Eigen::Vector3d& p_world_elbow_m, const HandTipOptions& options);

}  // namespace mmmsim::tracker

#pragma once
// Splitting the generic skin rule by colour, for skin-coloured clothing: when the generic HSV rule
// also accepts the shirt (a brown T-shirt is "skin" for it), trunk, arms and head form one region
// and the first frame has no head or hand blob. The accepted pixels are then clustered in
// (hue, saturation) and each cluster, with a band that stops half-way to the others, is a
// candidate skin rule; the tracker keeps the one whose blobs look like a head and two hands.
#include <opencv2/core.hpp>
#include <vector>

#include "mmmsim/tracker/skin_blobs.hpp"

namespace mmmsim::tracker {

/// Colour statistics of one cluster (OpenCV HSV units; hue in (−90, 90] so reds do not wrap).
struct ColourCluster {
  double mean_hue = 0, mean_sat = 0;
  double sd_hue = 0, sd_sat = 0;
  int pixels = 0;
};

/// k-means (Lloyd) of the (hue, saturation) of the pixels where `mask` is set, in `hsv` (CV_8UC3,
/// OpenCV HSV). Hue is weighted by `hue_scale` against saturation. Deterministic: at most
/// `max_samples` pixels on a regular stride, centres started at quantiles along the principal axis.
/// Returns the clusters with at least one pixel, largest first (empty when the mask is empty).
std::vector<ColourCluster> skinColourClusters(const cv::Mat& hsv, const cv::Mat& mask, int k, double hue_scale = 4.0,
                                              int max_samples = 20000);

/// `generic` narrowed to cluster `keep` (adaptedSkinOptions with its spread), then, for every other
/// cluster that still lies inside the band, the band is cut half-way between the two in the
/// dimension (hue or saturation) where they are further apart relative to their spreads.
SkinOptions clusterSkinOptions(const SkinOptions& generic, const std::vector<ColourCluster>& clusters, int keep);

}  // namespace mmmsim::tracker

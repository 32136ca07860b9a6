#pragma once
// Per-frame diagnostics of a tracked run against the ground truth, one row per frame and hand: what
// was measured, how far the estimate's hand and elbow are from the truth split into image x, image
// y and depth (left camera frame), and how far the measured blob centroid is from the skin centroid
// of the ground-truth configuration. The last column separates a biased measurement (the filter
// follows it) from a filter that leaves a good one; it is how the tracker's failures were diagnosed.
#include <string>

#include "mmmsim/tracker/evaluation.hpp"

namespace mmmsim::tracker {

/// CSV (header line, then frames × 2 rows, left hand first), millimetres and degrees:
/// frame, side, measured, cut, out_of_view, tip, elbow_end, blob_length_mm, forearm_to_ray_deg,
/// hand_err_{x,y,depth}_mm, elbow_err_{x,y,depth}_mm (estimate − truth), and
/// measured_minus_truth_cue_{x,y,depth}_mm (empty when the hand was not measured or the sequence
/// has no groundtruth/hmc.txt). forearm_to_ray_deg: angle between the true forearm and the left
/// camera's viewing ray through the true hand (0 = pointing at the camera or away).
/// Needs sequence.truth (UsageError otherwise); frames beyond the shorter of run and truth are left out.
std::string diagnosticsCsv(const TrackRun& run, const StereoSequence& sequence);

}  // namespace mmmsim::tracker

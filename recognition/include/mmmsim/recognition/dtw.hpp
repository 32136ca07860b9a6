#pragma once
// Dynamic time warping between two feature trajectories of equal length (frames × dims,
// row-major), with a Sakoe–Chiba band, per-dimension weights, early abandoning, and the LB_Keogh
// lower bound (Keogh & Ratanamahatana 2005) for pruning.
//
// Frame cost: Σ_d w_d (a_d − b_d)². DTW value: the least sum of frame costs along a monotone path
// from (0, 0) to (n−1, n−1) with |i − j| ≤ band. LB_Keogh(q, env(t)) ≤ DTW(q, t) for the same band
// (every query frame i is matched to some t_j with |i − j| ≤ band, which lies inside the envelope).
#include <utility>
#include <vector>

#include "mmmsim/core/motion.hpp"

namespace mmmsim::recognition {

/// Upper and lower envelope of a trajectory over ±band frames.
struct Envelope {
  FrameMatrix upper, lower;
};
Envelope envelope(const FrameMatrix& values, int band);

/// LB_Keogh of `query` against a template's envelope (same size). Stops and returns a value
/// > `abandon_above` as soon as the partial sum exceeds it.
double lbKeogh(const FrameMatrix& query, const Envelope& env, const double* dim_weights, double abandon_above);

/// Reusable buffers for dtw() (no allocation per call once sized).
struct DtwScratch {
  std::vector<double> previous, current;
};

/// Banded DTW value (see above) of two trajectories of the same size; returns +∞ as soon as every
/// cell of a row exceeds `abandon_above` (the result could only be larger).
double dtw(const FrameMatrix& a, const FrameMatrix& b, int band, const double* dim_weights, double abandon_above,
           DtwScratch& scratch);

/// The optimal warping path (pairs (i, j), from (0, 0) to (n−1, n−1)), for barycentre averaging.
std::vector<std::pair<int, int>> dtwPath(const FrameMatrix& a, const FrameMatrix& b, int band, const double* dim_weights);

}  // namespace mmmsim::recognition

#pragma once
// Deterministic Gaussian image noise: the same (seed, stream) always gives the same noise, on
// any machine with the same OpenCV (cv::RNG's generator and its Ziggurat normal sampler).
#include <cstdint>
#include <opencv2/core.hpp>

namespace mmmsim::render {

/// Adds N(0, sigma²) noise (sigma in 8-bit grey levels) independently to every channel of every
/// pixel of an 8-bit image, rounding and saturating to [0, 255]. `stream` separates independent
/// noise streams of one seed (e.g. frame · 2 + camera). sigma ≤ 0 leaves the image unchanged.
/// `scratch` is reused between calls to avoid per-frame allocation.
void addGaussianNoise(cv::Mat& image_8u, double sigma, std::uint64_t seed, std::uint64_t stream, cv::Mat& scratch);

/// A well-mixed 64-bit value of (seed, stream) (splitmix64), never 0.
std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream);

}  // namespace mmmsim::render

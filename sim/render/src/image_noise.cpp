// Seeded Gaussian image noise (see image_noise.hpp).
#include "mmmsim/render/image_noise.hpp"

namespace mmmsim::render {

std::uint64_t mixSeed(std::uint64_t seed, std::uint64_t stream) {
  std::uint64_t z = seed + 0x9E3779B97F4A7C15ull * (stream + 1);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return z ? z : 0x9E3779B97F4A7C15ull;
}

void addGaussianNoise(cv::Mat& image_8u, double sigma, std::uint64_t seed, std::uint64_t stream, cv::Mat& scratch) {
  if (!(sigma > 0) || image_8u.empty()) return;
  CV_Assert(image_8u.depth() == CV_8U);
  cv::RNG rng(mixSeed(seed, stream));
  scratch.create(image_8u.rows, image_8u.cols, CV_MAKETYPE(CV_16S, image_8u.channels()));
  rng.fill(scratch, cv::RNG::NORMAL, cv::Scalar::all(0), cv::Scalar::all(sigma));
  cv::add(image_8u, scratch, image_8u, cv::noArray(), CV_8U);
}

}  // namespace mmmsim::render

#include "mmmsim/tracker/skin_colour_split.hpp"

#include <algorithm>
#include <cmath>
#include <Eigen/Core>
#include <Eigen/Eigenvalues>

namespace mmmsim::tracker {

namespace {

double signedHue(int h) { return h > 90 ? h - 180 : h; }

// The hue band of a rule as one signed interval [lo, hi] (lo < 0: the wrapped reds).
void hueBand(const SkinOptions& o, int& lo, int& hi) {
  hi = o.hue_high;
  lo = o.hue_low > 0 ? o.hue_low : (o.hue_wrap_low < 180 ? o.hue_wrap_low - 180 : 0);
}

void setHueBand(SkinOptions& o, int lo, int hi) {
  o.hue_high = hi;
  if (lo > 0) {
    o.hue_low = lo;
    o.hue_wrap_low = 181;
  } else {
    o.hue_low = 0;
    o.hue_wrap_low = 180 + lo;
  }
}

}  // namespace

std::vector<ColourCluster> skinColourClusters(const cv::Mat& hsv, const cv::Mat& mask, int k, double hue_scale, int max_samples) {
  CV_Assert(hsv.type() == CV_8UC3 && mask.type() == CV_8UC1 && hsv.size() == mask.size());
  k = std::max(1, k);
  const int total = cv::countNonZero(mask);
  if (total == 0) return {};
  const int stride = std::max(1, total / std::max(1, max_samples));
  std::vector<Eigen::Vector2d> x;  // (hue · scale, sat)
  x.reserve(static_cast<size_t>(total / stride + 1));
  int seen = 0;
  for (int y = 0; y < hsv.rows; ++y) {
    const cv::Vec3b* p = hsv.ptr<cv::Vec3b>(y);
    const std::uint8_t* m = mask.ptr<std::uint8_t>(y);
    for (int c = 0; c < hsv.cols; ++c) {
      if (!m[c]) continue;
      if (seen++ % stride == 0) x.emplace_back(hue_scale * signedHue(p[c][0]), static_cast<double>(p[c][1]));
    }
  }
  const size_t n = x.size();
  // Start: quantiles along the principal axis of the samples.
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& v : x) mean += v;
  mean /= static_cast<double>(n);
  Eigen::Matrix2d cov = Eigen::Matrix2d::Zero();
  for (const auto& v : x) cov += (v - mean) * (v - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> eig(cov);
  const Eigen::Vector2d axis = eig.eigenvectors().col(1);
  std::vector<double> t(n);
  for (size_t i = 0; i < n; ++i) t[i] = (x[i] - mean).dot(axis);
  std::vector<double> sorted = t;
  std::sort(sorted.begin(), sorted.end());
  std::vector<Eigen::Vector2d> centre(static_cast<size_t>(k));
  for (int j = 0; j < k; ++j) {
    const double q = (j + 0.5) / k;
    centre[static_cast<size_t>(j)] = mean + sorted[std::min(n - 1, static_cast<size_t>(q * static_cast<double>(n)))] * axis;
  }
  std::vector<int> label(n, 0);
  for (int iter = 0; iter < 20; ++iter) {
    bool changed = false;
    for (size_t i = 0; i < n; ++i) {
      int best = 0;
      double best_d = (x[i] - centre[0]).squaredNorm();
      for (int j = 1; j < k; ++j) {
        const double d = (x[i] - centre[static_cast<size_t>(j)]).squaredNorm();
        if (d < best_d) {
          best_d = d;
          best = j;
        }
      }
      if (label[i] != best) changed = true;
      label[i] = best;
    }
    std::vector<Eigen::Vector2d> sum(static_cast<size_t>(k), Eigen::Vector2d::Zero());
    std::vector<int> count(static_cast<size_t>(k), 0);
    for (size_t i = 0; i < n; ++i) {
      sum[static_cast<size_t>(label[i])] += x[i];
      ++count[static_cast<size_t>(label[i])];
    }
    for (int j = 0; j < k; ++j)
      if (count[static_cast<size_t>(j)] > 0) centre[static_cast<size_t>(j)] = sum[static_cast<size_t>(j)] / count[static_cast<size_t>(j)];
    if (!changed && iter > 0) break;
  }
  std::vector<ColourCluster> out(static_cast<size_t>(k));
  std::vector<Eigen::Vector2d> sq(static_cast<size_t>(k), Eigen::Vector2d::Zero());
  for (size_t i = 0; i < n; ++i) {
    ColourCluster& c = out[static_cast<size_t>(label[i])];
    const Eigen::Vector2d v(x[i].x() / hue_scale, x[i].y());
    c.mean_hue += v.x();
    c.mean_sat += v.y();
    sq[static_cast<size_t>(label[i])] += v.cwiseProduct(v);
    ++c.pixels;
  }
  for (int j = 0; j < k; ++j) {
    ColourCluster& c = out[static_cast<size_t>(j)];
    if (c.pixels == 0) continue;
    c.mean_hue /= c.pixels;
    c.mean_sat /= c.pixels;
    c.sd_hue = std::sqrt(std::max(0.0, sq[static_cast<size_t>(j)].x() / c.pixels - c.mean_hue * c.mean_hue));
    c.sd_sat = std::sqrt(std::max(0.0, sq[static_cast<size_t>(j)].y() / c.pixels - c.mean_sat * c.mean_sat));
    c.pixels = c.pixels * stride;  // about the pixel count before subsampling
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const ColourCluster& c) { return c.pixels == 0; }), out.end());
  std::stable_sort(out.begin(), out.end(), [](const ColourCluster& a, const ColourCluster& b) { return a.pixels > b.pixels; });
  return out;
}

SkinOptions clusterSkinOptions(const SkinOptions& generic, const std::vector<ColourCluster>& clusters, int keep) {
  const ColourCluster& self = clusters.at(static_cast<size_t>(keep));
  Blob reference;
  reference.mean_hue = self.mean_hue;
  reference.mean_sat = self.mean_sat;
  reference.sd_hue = self.sd_hue;
  reference.sd_sat = self.sd_sat;
  SkinOptions o = adaptedSkinOptions(generic, reference);
  for (size_t j = 0; j < clusters.size(); ++j) {
    if (static_cast<int>(j) == keep) continue;
    const ColourCluster& other = clusters[j];
    int lo = 0, hi = 0;
    hueBand(o, lo, hi);
    const bool inside = other.mean_hue >= lo && other.mean_hue <= hi && other.mean_sat >= o.sat_low && other.mean_sat <= o.sat_high;
    if (!inside) continue;
    const double sep_hue = std::abs(other.mean_hue - self.mean_hue) / std::max(1.0, self.sd_hue + other.sd_hue);
    const double sep_sat = std::abs(other.mean_sat - self.mean_sat) / std::max(1.0, self.sd_sat + other.sd_sat);
    if (sep_sat >= sep_hue) {
      const double mid = 0.5 * (self.mean_sat + other.mean_sat);
      if (other.mean_sat > self.mean_sat)
        o.sat_high = std::min(o.sat_high, static_cast<int>(std::floor(mid)));
      else
        o.sat_low = std::max(o.sat_low, static_cast<int>(std::ceil(mid)));
    } else {
      const double mid = 0.5 * (self.mean_hue + other.mean_hue);
      if (other.mean_hue > self.mean_hue)
        hi = std::min(hi, static_cast<int>(std::floor(mid)));
      else
        lo = std::max(lo, static_cast<int>(std::ceil(mid)));
      setHueBand(o, lo, hi);
    }
  }
  return o;
}

}  // namespace mmmsim::tracker

#include "mmmsim/tracker/synthetic_view.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <opencv2/imgproc.hpp>
#include <vector>

#include "mmmsim/tracker/contour.hpp"

namespace mmmsim::tracker {

namespace {

// Outline polygon of a placed cone/capsule or sphere, in pixels.
std::vector<cv::Point> outline(const PlacedPrimitive& p, const PinholeCamera& cam) {
  std::vector<cv::Point> poly;
  auto add = [&](const Eigen::Vector2d& q) { poly.emplace_back(cvRound(q.x() * 16), cvRound(q.y() * 16)); };
  double za = 0, zb = 0;
  const Eigen::Vector2d ca = cam.project(p.a_m, &za);
  if (p.shape == Shape::Ellipsoid) {
    Eigen::Vector3d u1, u2;
    ellipsoidRimBasis(p, cam.p_world_centre_m, u1, u2);
    for (int k = 0; k < 48; ++k) add(cam.project(p.a_m + std::cos(k * std::numbers::pi / 24) * u1 + std::sin(k * std::numbers::pi / 24) * u2));
    std::vector<cv::Point> hull;
    cv::convexHull(poly, hull);
    return hull;
  }
  if (p.shape == Shape::Sphere) {
    const double d = (p.a_m - cam.p_world_centre_m).norm();
    const double r = cam.fx * p.ra_m / std::sqrt(d * d - p.ra_m * p.ra_m);
    for (int k = 0; k < 48; ++k) add(ca + r * Eigen::Vector2d(std::cos(k * std::numbers::pi / 24), std::sin(k * std::numbers::pi / 24)));
    return poly;
  }
  const Eigen::Vector2d cb = cam.project(p.b_m, &zb);
  Eigen::Vector3d n = (p.b_m - p.a_m).cross(0.5 * (p.a_m + p.b_m) - cam.p_world_centre_m);
  n.normalize();
  const Eigen::Vector2d d = cb - ca;
  const double dir = std::atan2(d.y(), d.x());
  auto arc = [&](const Eigen::Vector2d& c, double r, double from) {
    for (int k = 0; k <= 12; ++k) {
      const double t = from + std::numbers::pi * k / 12;
      add(c + r * Eigen::Vector2d(std::cos(t), std::sin(t)));
    }
  };
  add(cam.project(p.a_m - p.ra_m * n));
  add(cam.project(p.b_m - p.rb_m * n));
  if (p.shape == Shape::Capsule) arc(cb, cam.fx * p.rb_m / zb, dir - 0.5 * std::numbers::pi);
  add(cam.project(p.b_m + p.rb_m * n));
  add(cam.project(p.a_m + p.ra_m * n));
  if (p.shape == Shape::Capsule) arc(ca, cam.fx * p.ra_m / za, dir + 0.5 * std::numbers::pi);
  std::vector<cv::Point> hull;
  cv::convexHull(poly, hull);
  return hull;
}

}  // namespace

cv::Mat drawSyntheticView(const HmcGeometry& g, const HmcPose& pose, const PinholeCamera& cam, const SyntheticAppearance& a) {
  cv::Mat img(cam.height, cam.width, CV_8UC3, a.background_bgr);
  struct Item {
    double depth;
    int index;
  };
  std::vector<Item> order;
  for (int i = 0; i < static_cast<int>(g.primitives.size()); ++i) {
    const PlacedPrimitive p = place(g.primitives[i], pose);
    double za = 0, zb = 0;
    cam.project(p.a_m, &za);
    cam.project(p.b_m, &zb);
    if (za > 0.05 && zb > 0.05) order.push_back({0.5 * (za + zb), i});
  }
  std::sort(order.begin(), order.end(), [](const Item& x, const Item& y) { return x.depth > y.depth; });
  for (const Item& it : order) {
    const Primitive& prim = g.primitives[it.index];
    // A little shading per segment so that overlapping limbs of one colour still show an edge.
    const double shade = 1.0 - 0.08 * static_cast<int>(prim.segment);
    const bool skin = prim.skin == Skin::Head || prim.skin == Skin::Hand || (a.short_sleeves && prim.skin == Skin::Forearm);
    const cv::Scalar colour = skin ? a.skin_bgr : a.clothing_bgr * shade;
    const std::vector<cv::Point> poly = outline(place(prim, pose), cam);
    cv::fillConvexPoly(img, poly, colour, cv::LINE_AA, 4);
  }
  if (a.noise_sigma > 0) {
    cv::Mat noise(img.size(), CV_16SC3);
    cv::RNG rng(a.noise_seed);
    rng.fill(noise, cv::RNG::NORMAL, 0, a.noise_sigma);
    cv::Mat sum;
    img.convertTo(sum, CV_16SC3);
    sum += noise;
    sum.convertTo(img, CV_8UC3);
  }
  return img;
}

}  // namespace mmmsim::tracker

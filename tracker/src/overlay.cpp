#include "mmmsim/tracker/overlay.hpp"

#include <opencv2/imgproc.hpp>
#include <vector>

namespace mmmsim::tracker {
namespace {

// Head to each shoulder, shoulder → elbow → wrist → hand, per side.
std::vector<std::pair<TruthPoint, TruthPoint>> bones() {
  using P = TruthPoint;
  return {{P::Head, P::LeftShoulder},     {P::Head, P::RightShoulder},   {P::LeftShoulder, P::RightShoulder},
          {P::LeftShoulder, P::LeftElbow}, {P::LeftElbow, P::LeftWrist},  {P::LeftWrist, P::LeftHand},
          {P::RightShoulder, P::RightElbow}, {P::RightElbow, P::RightWrist}, {P::RightWrist, P::RightHand}};
}

void drawSkeleton(cv::Mat& image, const PinholeCamera& camera, const std::array<Eigen::Vector3d, kTruthPointCount>& p_world_m,
                  const cv::Scalar& colour) {
  std::array<cv::Point, kTruthPointCount> px;
  std::array<bool, kTruthPointCount> in_front{};
  for (int i = 0; i < kTruthPointCount; ++i) {
    double z_cam = 0;
    const Eigen::Vector2d uv = camera.project(p_world_m[static_cast<size_t>(i)], &z_cam);
    in_front[static_cast<size_t>(i)] = z_cam > 0;
    px[static_cast<size_t>(i)] = cv::Point(static_cast<int>(std::lround(uv.x())), static_cast<int>(std::lround(uv.y())));
  }
  for (const auto& [a, b] : bones()) {
    const auto ia = static_cast<size_t>(a), ib = static_cast<size_t>(b);
    if (in_front[ia] && in_front[ib]) cv::line(image, px[ia], px[ib], colour, 2, cv::LINE_AA);
  }
  for (int i = 0; i < kTruthPointCount; ++i)
    if (in_front[static_cast<size_t>(i)]) cv::circle(image, px[static_cast<size_t>(i)], i == 0 ? 6 : 4, colour, -1, cv::LINE_AA);
}

// Top view (world x right, y away from the robot, z up; the inset's up is +y): depth errors
// along the viewing ray, invisible in the image, show here. 2 m across, centred on the estimate's head.
void drawTopView(cv::Mat& image, const std::array<Eigen::Vector3d, kTruthPointCount>& est, const TruthFrame* truth) {
  constexpr int kSize_px = 150;
  constexpr double kSpan_m = 2.0;
  const cv::Rect box(image.cols - kSize_px - 6, image.rows - kSize_px - 6, kSize_px, kSize_px);
  cv::Mat roi = image(box);
  roi *= 0.35;
  cv::rectangle(image, box, cv::Scalar(200, 200, 200), 1);
  const Eigen::Vector3d centre = est[static_cast<size_t>(TruthPoint::Head)];
  const auto toPx = [&](const Eigen::Vector3d& p) {
    return cv::Point(static_cast<int>(std::lround((0.5 + (p.x() - centre.x()) / kSpan_m) * kSize_px)),
                     static_cast<int>(std::lround((0.5 - (p.y() - centre.y()) / kSpan_m) * kSize_px)));
  };
  const auto draw = [&](const std::array<Eigen::Vector3d, kTruthPointCount>& p, const cv::Scalar& colour) {
    // Drawn into the region's view of the image, so lines leaving the box are clipped at its edge.
    for (const auto& [a, b] : bones()) cv::line(roi, toPx(p[static_cast<size_t>(a)]), toPx(p[static_cast<size_t>(b)]), colour, 1, cv::LINE_AA);
  };
  if (truth) draw(*truth, cv::Scalar(40, 40, 230));
  draw(est, cv::Scalar(60, 200, 60));
  cv::putText(roi, "top view, 2 m", cv::Point(4, 14), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

Eigen::Vector3d estimatePoint(const HmcPose& pose, TruthPoint point) {
  switch (point) {
    case TruthPoint::Head: return pose.p_world_head_m;
    case TruthPoint::LeftShoulder: return pose.p_world_shoulder_m[0];
    case TruthPoint::RightShoulder: return pose.p_world_shoulder_m[1];
    case TruthPoint::LeftElbow: return pose.p_world_elbow_m[0];
    case TruthPoint::RightElbow: return pose.p_world_elbow_m[1];
    case TruthPoint::LeftWrist: return pose.p_world_wrist_m[0];
    case TruthPoint::RightWrist: return pose.p_world_wrist_m[1];
    case TruthPoint::LeftHand: return pose.p_world_hand_m[0];
    case TruthPoint::RightHand: return pose.p_world_hand_m[1];
  }
  return Eigen::Vector3d::Zero();
}

cv::Mat drawTrackedFrame(const cv::Mat& left_bgr, const PinholeCamera& left, const HmcPose& estimate, const TruthFrame* truth,
                         const std::string& caption) {
  cv::Mat out = left_bgr.clone();
  if (truth) drawSkeleton(out, left, *truth, cv::Scalar(40, 40, 230));
  std::array<Eigen::Vector3d, kTruthPointCount> est;
  for (int i = 0; i < kTruthPointCount; ++i) est[static_cast<size_t>(i)] = estimatePoint(estimate, static_cast<TruthPoint>(i));
  drawSkeleton(out, left, est, cv::Scalar(60, 200, 60));
  drawTopView(out, est, truth);
  // Caption on a dark band, legend below it.
  cv::rectangle(out, cv::Rect(0, 0, out.cols, 38), cv::Scalar(0, 0, 0), cv::FILLED);
  cv::putText(out, caption, cv::Point(6, 15), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
  cv::putText(out, "green: estimate", cv::Point(6, 32), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(60, 200, 60), 1, cv::LINE_AA);
  if (truth) cv::putText(out, "red: ground truth", cv::Point(140, 32), cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(40, 40, 230), 1, cv::LINE_AA);
  return out;
}

}  // namespace mmmsim::tracker

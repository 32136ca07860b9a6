#include "report_pictures.hpp"

#include <exception>

#include "mmmsim/render/pose_picture.hpp"

namespace mmmsim::cli {

validate::WorstFramePicture worstFramePicture(const validate::CheckResult& result, const validate::CheckInput& input) {
  std::string why;
  const auto scene = validate::worstFrameScene(result, input, &why);
  if (!scene) return {std::nullopt, why};
  try {
    // −90° looks from in front of the robot (it faces +y), −130° from its front right.
    std::vector<render::PoseView> views(2);
    views[0] = {scene->qpos, scene->hot_geoms, -90.0, -12.0, 2.4, std::nullopt};
    views[1] = {scene->qpos, scene->hot_geoms, -130.0, -12.0, 2.4, std::nullopt};
    return {render::renderPosesPng(*input.model, views),
            scene->caption + " (red: the offending geoms; left: front view, right: three-quarter view)"};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("rendering failed: ") + e.what()};
  }
}

validate::WorstFramePicture twoPosePicture(const mjModel& model, const Eigen::VectorXd& qpos_left, const Eigen::VectorXd& qpos_right,
                                           const Eigen::Vector3d& lookat_m, const std::string& caption) {
  try {
    std::vector<render::PoseView> views(2);
    views[0] = {qpos_left, {}, -110.0, -10.0, 1.6, lookat_m};
    views[1] = {qpos_right, {}, -110.0, -10.0, 1.6, lookat_m};
    return {render::renderPosesPng(model, views), caption};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("rendering failed: ") + e.what()};
  }
}

}  // namespace mmmsim::cli

// mmmsim adapt MOTION --out TRAJ [--robot armar3] [--report R.json] [--html R.html]
//               [--timing stretch|keep] [--filter-hz F] [--clearance MM] [--profile P] [thresholds …]
// From a human MMM motion to a robot trajectory that passes `mmmsim check` with the same profile
// and thresholds (validate/adapt/adapt.hpp): filter, constrained retargeting, timing, re-check.
// TRAJ is written only when the output passes; otherwise exit 1 and the report says what could
// not be satisfied where. Exit 2 (nothing written) for anything `check` rejects as input.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

#include "adapt_command.hpp"
#include "command.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/sim/qpos_map.hpp"
#include "mmmsim/validate/adapt/adapt_report.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/render/motion_view.hpp"
#include "mmmsim/render/viewer.hpp"
#include "report_pictures.hpp"

namespace mmmsim::cli {
namespace {


/// f2 and adapted at the path frame with the largest deviation, side by side.
validate::WorstFramePicture deviationPicture(const adapt::AdaptResult& r) {
  if (r.frame_largest_deviation < 0) return {std::nullopt, "no frame deviates"};
  const validate::Robot& robot = *r.input_check.robot;  // set even when no output was made
  const sim::QposMap map(robot.layout, robot.model);
  const Eigen::VectorXd qpos0 = Eigen::Map<const Eigen::VectorXd>(robot.model->qpos0, robot.model.nq());
  Eigen::VectorXd before = qpos0, after = qpos0;
  map.toQpos(r.f2_raw.frames.row(r.frame_largest_deviation).data(), before.data());
  map.toQpos(r.path.frames.row(r.frame_largest_deviation).data(), after.data());
  // Look at the upper body: between the hands and the head of the adapted pose.
  sim::Data data(robot.model);
  data.setQpos(after.data());
  Eigen::Vector3d lookat_m = Eigen::Vector3d::Zero();
  for (const char* body : {"Hand_L", "Hand_R", "Head_Tilt"}) lookat_m += Eigen::Map<const Eigen::Vector3d>(data->xpos + 3 * robot.model.requireBody(body)) / 3.0;
  return twoPosePicture(*robot.model.get(), before, after, lookat_m,
                        fmt::format("frame {} ({:.2f}° largest segment deviation): left f2's output, right adapted", r.frame_largest_deviation,
                                    r.largest_deviation_deg));
}

/// Robots by definition: the human and the robot side by side at the path frame with the largest
/// segment error against the MMM (the view's picture: the robot turned into the MMM's world).
validate::WorstFramePicture humanAndRobotPicture(const adapt::AdaptResult& r, const Motion& mmm, double mmm_height_m) {
  if (r.frame_largest_deviation < 0 || r.path.frameCount() != mmm.frameCount()) return {std::nullopt, "no path"};
  try {
    const validate::Robot& robot = *r.input_check.robot;
    models::MmmParams p;
    p.height_m = mmm_height_m;
    p.allowed_collisions = false;
    render::MotionView view(models::buildMmm(p), mmm, render::ViewRobot{robot.model, r.path, robot.definition->R_mmm_robot()});
    render::ViewerOptions o;
    o.width = 960;
    o.height = 540;
    std::vector<unsigned char> png;
    if (!cv::imencode(".png", render::renderViewFrame(view, r.frame_largest_deviation, o), png)) throw std::runtime_error("cannot encode the PNG");
    return {std::string(png.begin(), png.end()),
            fmt::format("frame {} ({:.1f}° largest segment error against the MMM): the human (MMM) and the adapted {}", r.frame_largest_deviation,
                        r.largest_deviation_deg, robot.name)};
  } catch (const std::exception& e) {
    return {std::nullopt, std::string("rendering failed: ") + e.what()};
  }
}

int runAdapt(const CLI::App& sub, const AdaptArgs& a) {
  std::vector<std::filesystem::path> inputs = checkInputs(a.check);
  inputs.push_back(a.motion);
  if (!a.robot_mjcf.empty()) inputs.push_back(a.robot_mjcf);
  if (std::filesystem::path(a.robot).extension() == ".json") inputs.push_back(a.robot);
  for (const std::string& out : {a.out, a.report, a.html})
    if (!out.empty()) ensureNotAnInput(out, inputs);
  if (a.out == a.report || a.out == a.html || (!a.report.empty() && a.report == a.html)) throw UsageError("--out, --report and --html must name different files");
  const AdaptOutcome o = adaptMotionFile(sub, a, adaptCommandRobot(a), !a.report.empty(), !a.html.empty());
  std::cout << o.summary;
  writeFilesAtomically({{o.result.pass ? a.out : std::string(), o.trajectory}, {a.report, o.json}, {a.html, o.html}});
  return o.exit_code();
}

}  // namespace

std::shared_ptr<const validate::Robot> adaptCommandRobot(const AdaptArgs& a) { return validate::robotByNameAndMjcf(a.robot, a.robot_mjcf); }

AdaptOutcome adaptMotionFile(const CLI::App& sub, const AdaptArgs& a, const std::shared_ptr<const validate::Robot>& robot, bool want_json,
                             bool want_html) {
  if (a.timing != "stretch" && a.timing != "keep") throw UsageError("--timing is stretch or keep, not '" + a.timing + "'");
  if (!(a.filter_hz >= 0) || !std::isfinite(a.filter_hz)) throw UsageError("--filter-hz must be ≥ 0 (0: off)");
  if (!(a.buffer_mm >= 0) || a.buffer_mm > 30) throw UsageError("--buffer must be within 0–30 mm");
  std::string read_as;
  std::optional<double> source_height_m;
  const Motion mmm = readCheckInput(a.motion, "mmm", mmmLayout(), read_as, nullptr, &source_height_m);
  adapt::AdaptOptions options;
  options.filter.cutoff_hz = a.filter_hz;
  options.filter.order = a.filter_order;
  options.retarget = !a.no_retarget;
  options.retarget_options.buffer_m = a.buffer_mm * 1e-3;
  options.timing = a.timing == "keep" ? adapt::TimingMode::Keep : adapt::TimingMode::Stretch;
  options.max_rounds = a.max_rounds;
  options.check = checkSettings(sub, a.check, *robot);
  options.mmm_height_m = a.height_m.value_or(source_height_m.value_or(kDefaultBodyHeight_m));
  AdaptOutcome o{adapt::adaptMotion(mmm, robot, options), {}, {}, {}, {}};
  const adapt::AdaptResult& result = o.result;
  const adapt::AdaptReportInfo info{robot->name, a.motion, a.out, a.check.profile, MMMSIM_VERSION};
  if (result.pass) o.trajectory = formatMotionText(result.output);
  if (want_json) o.json = adapt::adaptReportJson(result, options, info).dump(2) + "\n";
  if (want_html)
    o.html = adapt::adaptReportHtml(result, options, info,
                                    a.no_picture            ? validate::WorstFramePicture{std::nullopt, "not rendered (--no-picture)"}
                                    : result.converter == "f2" ? deviationPicture(result)
                                                               : humanAndRobotPicture(result, mmm, options.mmm_height_m));
  o.summary = adapt::adaptSummary(result, options, info);
  return o;
}

void addAdaptOptions(CLI::App* sub, AdaptArgs& args) {
  AdaptArgs* a = &args;
  sub->add_option("--robot", a->robot, "robot: armar3 (f2), g1 (needs --robot-mjcf), or a robot definition .json (models/README.md)")->capture_default_str();
  sub->add_option("--robot-mjcf", a->robot_mjcf, "the MJCF of a robot given by a definition (G1: its scene.xml, with floor and contact pairs)");
  sub->add_option("--height", a->height_m, "MMM body height [m] for a robot given by a definition (default: the file's, else 1.75)")
      ->check(CLI::Range(0.5, 2.5));
  sub->add_option("--timing", a->timing, "stretch: re-time under the velocity/acceleration limits; keep: keep timestamps, smooth")->capture_default_str();
  sub->add_option("--filter-hz", a->filter_hz, "capture-noise low-pass cutoff [Hz] (zero-phase Butterworth; 0: off)")->capture_default_str();
  sub->add_option("--filter-order", a->filter_order, "Butterworth order of one pass")->capture_default_str();
  sub->add_option("--buffer", a->buffer_mm, "planning buffer beyond the clearance [mm]")->capture_default_str();
  sub->add_option("--max-rounds", a->max_rounds, "re-check rounds before giving up")->capture_default_str();
  sub->add_flag("--no-retarget", a->no_retarget, "skip the constrained retargeting (f2's output, filtered and timed)");
  sub->add_flag("--no-picture", a->no_picture, "HTML report without the rendered frame");
  addCheckOptions(sub, a->check);
}

void registerAdapt(CLI::App& app) {
  auto a = std::make_shared<AdaptArgs>();
  CLI::App* sub = app.add_subcommand("adapt", "Human MMM motion → a robot trajectory that passes `check` (exit 0 written, 1 not satisfiable, 2 input error)");
  sub->add_option("MOTION", a->motion, "the human motion: MMM seed text, KIT MMM XML, BVH, or a scenario .json (a C3D: `mmmsim fit` first)")
      ->required();
  sub->add_option("--out", a->out, "write the robot trajectory here (seed text format, robot layout; only when it passes)")->required();
  sub->add_option("--report", a->report, "write the JSON report (docs/adapt_report_schema.md) here");
  sub->add_option("--html", a->html, "write the self-contained HTML report here");
  addAdaptOptions(sub, *a);
  addCommand(app, sub, [sub, a] { return runAdapt(*sub, *a); });
}

}  // namespace mmmsim::cli

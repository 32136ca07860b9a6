// mmmsim score --from mmm --to armar3|g1|ROBOT.json [--robot-mjcf F] MOTION [--json]: converter accuracy measured on the models
// in MuJoCo (validate/score). JSON keys: docs/score.md.
#include <fmt/format.h>

#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "check_args.hpp"
#include "command.hpp"
#include "score_command.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/models/robot_profile.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/validate/converter_score.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim::cli {
namespace {

using json = nlohmann::ordered_json;

json summaryJson(const validate::Summary& s) { return {{"mean", s.mean}, {"median", s.median}, {"p95", s.p95}, {"max", s.max}}; }

}  // namespace

void addScoreOptions(CLI::App* sub, ScoreOptions& o) {
  ScoreOptions* opt = &o;
  sub->add_option("--from", opt->from, "source model of MOTION (mmm)")->capture_default_str();
  sub->add_option("--to", opt->to, "target: armar3 (f2), g1 or a robot definition .json (generic retargeting; needs --robot-mjcf)")->capture_default_str();
  sub->add_option("--robot-mjcf", opt->robot_mjcf, "--to a robot definition: its MJCF (G1: scene.xml of ../shared/data/robots/unitree_g1)");
  sub->add_flag("--per-frame", opt->per_frame, "with --json: include the per-frame errors");
  sub->add_flag("--clamp", opt->clamp, "score the clamped conversion (as `convert --clamp` writes it)");
  sub->add_option("--profile", opt->profile, "robot profile JSON overriding the ARMAR-III joint ranges");
  sub->add_option_function<double>("--height", [opt](double h) { opt->height_m = h, opt->mmm_height = h; }, "MMM body height [m] (default 1.75; robots by definition: the file's, if it has one)");
  sub->add_option("--mass", opt->mass_kg, "MMM body mass [kg]")->capture_default_str();
}

validate::ConverterScore scoreMotionFile(const ScoreOptions& o) {
  const ScoreOptions* opt = &o;
  // armar3 has a definition too, but its converter is f2 (score measures f2 there).
  const bool by_definition = opt->to != "armar3" && models::namesRobotDefinition(opt->to);
  if (opt->from != "mmm" || (opt->to != "armar3" && !by_definition))
    throw UsageError("score supports --from mmm --to armar3, g1 or a robot definition .json (got --from " + opt->from + " --to " + opt->to + ")");
  if (!by_definition && !opt->robot_mjcf.empty()) throw UsageError("--robot-mjcf applies to --to a robot definition (g1 or a .json) only");
  if (by_definition) {
    if (opt->clamp || !opt->profile.empty()) throw UsageError("--clamp and --profile apply to --to armar3 (f2) only");
    std::string read_as;
    std::optional<double> file_height_m;
    const Motion mmm = readCheckInput(opt->motion, "mmm", mmmLayout(), read_as, nullptr, &file_height_m);
    const auto robot = validate::robotByNameAndMjcf(opt->to, opt->robot_mjcf);
    const converters::RobotRetarget retarget(robot->model, robot->layout, *robot->definition,
                                             opt->mmm_height.value_or(file_height_m.value_or(kDefaultBodyHeight_m)));
    return validate::scoreMmmToRobot(mmm, retarget, *robot->model.get(), robot->name);
  }
  const Motion mmm = readMotionText(opt->motion, mmmLayout());
  models::Armar3Params armar_params;
  armar_params.allowed_collisions = false;  // kinematics only: no contacts are evaluated
  models::ModelDescription armar = models::buildArmar3(armar_params);
  if (!opt->profile.empty()) {
    armar = models::RobotProfile::load(opt->profile).apply(armar, models::armar3JointAliases());
  }
  models::MmmParams mmm_params;
  mmm_params.height_m = opt->height_m;
  mmm_params.mass_kg = opt->mass_kg;
  mmm_params.allowed_collisions = false;
  const models::ModelDescription human = models::buildMmm(mmm_params);
  return validate::scoreMmmToArmar(mmm, human, armar, {opt->clamp});
}

nlohmann::ordered_json scoreJson(const validate::ConverterScore& s, const ScoreOptions& o) {
  json j;
  j["motion"] = o.motion;
  j["from"] = s.from;
  j["to"] = s.to;
  j["frames"] = s.frames;
  j["clamped"] = s.clamped;
  j["marked_frames"] = s.marked_frames;
  j["marked_share"] = s.marked_share;
  j["clamped_frames"] = s.clamped_frames;
  json segs = json::object();
  for (const validate::SegmentScore& g : s.segments) {
    json e{{"mmm_body", g.mmm_body}, {s.to == "armar3" ? "armar_body" : "robot_body", g.robot_body}, {"exact_by_structure", g.exact_by_structure},
           {"orientation_error_deg", summaryJson(g.summary)}};
    if (o.per_frame) e["per_frame_deg"] = g.error_deg;
    segs[g.segment] = e;
  }
  j["segments"] = segs;
  json hands = json::object();
  for (const validate::HandScore& h : s.hands) {
    json e{{"position_error_normalised", summaryJson(h.summary)},
           {"mmm_arm_length_mm", h.mmm_arm_length_mm},
           {"armar_arm_length_mm", h.armar_arm_length_mm}};
    if (o.per_frame) e["per_frame"] = h.error;
    hands[h.side] = e;
  }
  j["hands"] = hands;
  return j;
}

void registerScore(CLI::App& app) {
  auto opt = std::make_shared<ScoreOptions>();
  CLI::App* sub = app.add_subcommand("score", "Score a converter in MuJoCo: per-segment orientation errors and hand positions between the models");
  sub->add_option("MOTION", opt->motion, "source motion: the seed's text format (MMM layout); for a robot definition also KIT MMM XML, BVH or a scenario")->required();
  sub->add_flag("--json", opt->json, "print one JSON object (keys: docs/score.md)");
  addScoreOptions(sub, *opt);
  addCommand(app, sub, [opt] {
    const validate::ConverterScore s = scoreMotionFile(*opt);
    if (opt->json) {
      std::cout << scoreJson(s, *opt).dump(2) << "\n";
      return 0;
    }
    if (s.to != "armar3") std::cout << fmt::format("{}: {} frames mmm → {} (generic retargeting)\n", opt->motion, s.frames, s.to);
    else std::cout << fmt::format("{}: {} frames mmm → armar3{}; {} marked ({:.1f} %){}\n", opt->motion, s.frames, s.clamped ? " (clamped)" : "",
                             s.marked_frames, 100.0 * s.marked_share, s.clamped ? fmt::format(", {} frames clamped", s.clamped_frames) : "");
    std::cout << fmt::format("  {:<16} {:>12} {:>12} {:>12} {:>12}   (orientation error, degrees)\n", "segment", "mean", "median", "p95", "max");
    for (const validate::SegmentScore& g : s.segments)
      std::cout << fmt::format("  {:<16} {:>12.4g} {:>12.4g} {:>12.4g} {:>12.4g}{}\n", g.segment, g.summary.mean, g.summary.median, g.summary.p95,
                               g.summary.max, g.exact_by_structure || s.to != "armar3" ? "" : "   structures differ: expected");
    for (const validate::HandScore& h : s.hands)
      std::cout << fmt::format("  hand_{:<7} {:>12.4g} {:>12.4g} {:>12.4g} {:>12.4g}   (wrist − shoulder, fraction of arm length; arms {:.0f} / {:.0f} mm)\n",
                               h.side, h.summary.mean, h.summary.median, h.summary.p95, h.summary.max, h.mmm_arm_length_mm, h.armar_arm_length_mm);
    return 0;
  });
}

}  // namespace mmmsim::cli

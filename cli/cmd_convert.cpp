// mmmsim convert --from FMT --to FMT IN OUT: converts a motion between formats/models, always
// through the MMM (read: IN → MMM, write: MMM → OUT). Each format is one entry in formatTable():
// add a format by adding an entry (a reader to the MMM and/or a writer from it).
// Per-frame notes (marked, clamped, unreachable frames) go to a JSON file with --flags.
#include <fmt/format.h>

#include <algorithm>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>

#include "command.hpp"
#include "convert_command.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/f3_task6d.hpp"
#include "mmmsim/converters/layout_ranges.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/body_height.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/models/robot_definition.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim::cli {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;
using namespace mmmsim::converters;


// What the conversion saw, frame by frame, plus lazily built models.
class ConvertContext {
 public:
  explicit ConvertContext(const ConvertOptions& o) : opt(o) {}
  const ConvertOptions& opt;

  const models::ModelDescription& mmm() {
    if (!mmm_) {
      models::MmmParams p;
      p.height_m = heightM();
      p.mass_kg = massKg();
      p.allowed_collisions = false;  // kinematics only
      mmm_ = std::make_unique<models::ModelDescription>(models::buildMmm(p));
    }
    return *mmm_;
  }
  const std::shared_ptr<const ArmarCorrespondence>& armar() {
    if (!armar_) armar_ = kinematicArmarCorrespondence(opt.profile);
    return armar_;
  }

  /// A note about one frame from one stage ("f2", "f3", ...); the frame counts as marked if `marked`.
  void note(int frame, double t_ms, const std::string& stage, json details, bool marked) {
    json n;
    n["frame"] = frame;
    n["t_ms"] = t_ms;
    n["stage"] = stage;
    for (auto& [k, v] : details.items()) n[k] = v;
    notes.push_back(std::move(n));
    if (marked) marked_frames[frame] = true;
  }
  /// The MMM body: --height/--mass, else what the input file said (KIT, BVH), else 1.75 m / 70 kg.
  double heightM() const { return opt.height_m.value_or(source_height_m.value_or(kDefaultBodyHeight_m)); }
  double massKg() const { return opt.mass_kg.value_or(source_mass_kg.value_or(70.0)); }

  std::optional<double> source_height_m, source_mass_kg;  // from the input file, when it has them
  json notes = json::array();
  std::map<int, bool> marked_frames;
  int clamp_count = 0;
  int continuity_choices = 0;  // f2 frames where a second solution was within limits too
  std::vector<std::string> stages;  // e.g. "task6d → mmm (f3)", "mmm → armar3 (f2)"
  std::vector<std::string> warnings;  // "FILE: what" from reading and writing
  json retarget;                      // generic retargeting: what it measured (null otherwise)

 private:
  std::unique_ptr<models::ModelDescription> mmm_;
  std::shared_ptr<const ArmarCorrespondence> armar_;
};

/// One format: how to read it into an MMM motion and how to write an MMM motion as it.
struct Format {
  std::string name;
  std::string description;
  std::function<Motion(const fs::path&, ConvertContext&)> read;                 // empty: cannot be read
  std::function<void(const Motion& mmm, const fs::path&, ConvertContext&)> write;  // empty: cannot be written
};

int sideOf(const std::string& s) {
  if (s == "left") return 0;
  if (s == "right") return 1;
  throw UsageError("--side must be left or right, not '" + s + "'");
}

std::string jointName(int i) { return models::armar3Layout()->componentName(i); }

// --- readers -------------------------------------------------------------------------------------

Motion readMmm(const fs::path& p, ConvertContext&) { return readMotionText(p, mmmLayout()); }

Motion readHmc(const fs::path& p, ConvertContext& ctx) {
  ctx.stages.push_back("hmc → mmm (f1)");
  return hmcToMmm(readMotionText(p, hmcLayout()));
}

Motion readArmar3(const fs::path& p, ConvertContext& ctx) {
  ctx.stages.push_back("armar3 → mmm (inverse of f2)");
  const ArmarToMmm inverse(ctx.armar(), ctx.mmm());
  return inverse.convert(readMotionText(p, models::armar3Layout()));
}

Motion readTask6d(const fs::path& p, ConvertContext& ctx) {
  const ConvertOptions& o = ctx.opt;
  F3Options f3;
  f3.side = sideOf(o.side);
  const std::optional<EulerSequence> seq = EulerSequence::parse(o.euler);
  if (!seq) throw UsageError("--euler: unknown Euler sequence '" + o.euler + "' (e.g. ZYX, XZY, ZXZ)");
  f3.euler = *seq;
  const Motion task = readMotionText(p, task6dLayout());
  std::optional<Motion> torso;
  if (!o.torso.empty()) torso = readMotionText(o.torso, mmmLayout());
  ctx.stages.push_back(fmt::format("task6d → mmm (f3, {} arm, Euler {})", o.side, f3.euler.name()));
  std::vector<F3FrameReport> reports;
  Motion out = taskToMmm(task, torso ? &*torso : nullptr, ctx.mmm(), f3, &reports);
  for (int f = 0; f < out.frameCount(); ++f) {
    const F3FrameReport& r = reports[static_cast<size_t>(f)];
    if (!r.marked()) continue;
    ctx.note(f, out.timestamps_ms[static_cast<size_t>(f)], "f3",
             {{"reachable", r.reachable},
              {"outside_human_limits", r.outside_human_limits},
              {"position_error_mm", r.position_error_mm},
              {"orientation_error_rad", r.orientation_error_rad}},
             true);
  }
  return out;
}

// KIT MMM XML and BVH go through the shared format layer (format_io), as `info` and `check` do.
FormatOptions formatOptions(const ConvertContext& ctx) {
  FormatOptions io;
  io.bvh_mapping = ctx.opt.bvh_mapping;
  io.bvh_unit = ctx.opt.bvh_unit;
  io.height_m = ctx.opt.height_m;
  io.mass_kg = ctx.opt.mass_kg;
  return io;
}

Motion readOther(const fs::path& p, ConvertContext& ctx, MotionFormat format, const char* stage) {
  MotionRead r = readMotionAnyDetailed(p, format, formatOptions(ctx));
  for (const std::string& w : r.warnings) ctx.warnings.push_back(p.string() + ": " + w);
  ctx.source_height_m = r.height_m;
  ctx.source_mass_kg = r.mass_kg;
  ctx.stages.push_back(stage);
  return std::move(r.motion);
}
Motion readKit(const fs::path& p, ConvertContext& ctx) { return readOther(p, ctx, MotionFormat::Kit, "kit → mmm (KIT MMM XML)"); }
Motion readBvhAsMmm(const fs::path& p, ConvertContext& ctx) { return readOther(p, ctx, MotionFormat::Bvh, "bvh → mmm (skeleton mapping)"); }

void writeOther(const Motion& mmm, const fs::path& p, ConvertContext& ctx, MotionFormat format, const char* stage) {
  FormatOptions io = formatOptions(ctx);
  io.height_m = ctx.heightM();
  io.mass_kg = ctx.massKg();
  ctx.stages.push_back(stage);
  for (const std::string& w : writeMotionAnyDetailed(p, mmm, format, io)) ctx.warnings.push_back(p.string() + ": " + w);
}
void writeKit(const Motion& mmm, const fs::path& p, ConvertContext& ctx) { writeOther(mmm, p, ctx, MotionFormat::Kit, "mmm → kit (KIT MMM XML)"); }
void writeBvh(const Motion& mmm, const fs::path& p, ConvertContext& ctx) { writeOther(mmm, p, ctx, MotionFormat::Bvh, "mmm → bvh"); }

// --- writers -------------------------------------------------------------------------------------

void writeMmm(const Motion& mmm, const fs::path& p, ConvertContext&) { writeMotionText(p, mmm); }

void writeHmc(const Motion& mmm, const fs::path& p, ConvertContext& ctx) {
  ctx.stages.push_back("mmm → hmc (projection)");
  writeMotionText(p, mmmToHmc(mmm, hmcProjectionRanges(ctx.mmm())));
}

json groupNames(uint8_t mask) {
  static const char* names[kGroupCount] = {"hip", "neck", "shoulder_l", "shoulder_r"};
  json a = json::array();
  for (int g = 0; g < kGroupCount; ++g)
    if (mask & (1u << g)) a.push_back(names[g]);
  return a;
}

void writeArmar3(const Motion& mmm, const fs::path& p, ConvertContext& ctx) {
  ctx.stages.push_back(ctx.opt.clamp ? "mmm → armar3 (f2, clamped)" : "mmm → armar3 (f2)");
  const ArmarCorrespondence& c = *ctx.armar();
  const MmmToArmar f2(ctx.armar());
  std::vector<Clamp> clamps;
  const Motion out = f2.convert(mmm, [&](int f, double* row, F2Flags& flags) {
    json d;
    if (flags.out_of_limits) {
      json joints = json::array();
      for (int i = 0; i < c.dof(); ++i)
        if (flags.out_of_limits & (1u << i))
          joints.push_back({{"joint", jointName(i)}, {"value_rad", row[i]},
                            {"range_rad", {c.ranges()[static_cast<size_t>(i)].lo, c.ranges()[static_cast<size_t>(i)].hi}}});
      d["out_of_limits"] = joints;
      d["max_violation_rad"] = flags.max_violation_rad;
    }
    if (flags.heading_undefined) d["heading_undefined"] = true;
    if (flags.ambiguous) ++ctx.continuity_choices;  // counted, not listed: common and harmless
    if (flags.singular) d["singular"] = groupNames(flags.singular);
    if (ctx.opt.clamp) {
      clamps.clear();
      if (clampToRanges(c, row, flags, &clamps) > 0) {
        json cl = json::array();
        for (const Clamp& k : clamps) cl.push_back({{"joint", jointName(k.joint)}, {"value_rad", k.value}, {"clamped_to_rad", k.limit}});
        d["clamped"] = cl;
        ctx.clamp_count += static_cast<int>(clamps.size());
      }
    }
    if (!d.empty()) ctx.note(f, mmm.timestamps_ms[static_cast<size_t>(f)], "f2", d, flags.marked());
  });
  writeMotionText(p, out);
}

const std::vector<Format>& formatTable();

/// --to NAME is a robot given by a definition: a shipped one ("g1") or a definition .json file. A
/// format's name stays the format ("armar3": f2, not the generic retargeting of armar3.json).
bool isRobotDefinitionTarget(const std::string& to) {
  for (const Format& f : formatTable())
    if (f.name == to) return false;
  return models::namesRobotDefinition(to);
}

/// Generic retargeting MMM → the robot of a definition (converters/robot_retarget), written in the
/// robot's layout (the seed's text format; its floating base as base_x … base_roll).
void writeRobotByDefinition(const Motion& mmm, const fs::path& p, ConvertContext& ctx) {
  const auto robot = validate::robotByNameAndMjcf(ctx.opt.to, ctx.opt.robot_mjcf);
  if (!robot->definition) throw UsageError("--to " + ctx.opt.to + ": not a robot given by a definition");
  converters::RobotRetargetOptions options = converters::retargetOptions(*robot->definition);
  options.balance.enabled = ctx.opt.balance;
  const RobotRetarget retarget(robot->model, robot->layout, *robot->definition, ctx.heightM(), options);
  RobotRetargetReport rep;
  const Motion out = retarget.retarget(mmm, &rep);
  ctx.stages.push_back(fmt::format("mmm → {} (generic retargeting, {:.0f} frames/s)", robot->name, rep.seconds > 0 ? rep.frames / rep.seconds : 0.0));
  json r;
  r["robot"] = robot->name;
  r["robot_mjcf"] = ctx.opt.robot_mjcf;
  r["frames_not_converged"] = rep.frames_not_converged;
  r["iterations"] = rep.iterations;
  json stance = json::object();
  for (size_t f = 0; f < rep.feet.size(); ++f) stance[rep.feet[f]] = rep.stance_frames[f];
  r["stance_frames"] = stance;
  r["passes"] = rep.passes;
  r["flights"] = {{"count", rep.flights}, {"frames", rep.flight_frames}, {"largest_shift_mm", rep.largest_flight_shift_mm}};
  r["merged_swings"] = rep.merged_swings;
  r["lengthened_double_supports"] = rep.lengthened_double_supports;
  const auto& b = rep.balance;
  r["balance"] = {{"applied", b.applied},
                  {"iterations", b.iterations},
                  {"support_frames", b.support_frames},
                  {"largest_pelvis_shift_mm", b.largest_pelvis_shift_mm},
                  {"com_outside_before", b.com_outside_before},
                  {"com_outside_after", b.com_outside_after},
                  {"zmp_outside_before", b.zmp_outside_before},
                  {"zmp_outside_after", b.zmp_outside_after},
                  {"com_margin_min_before_mm", b.com_margin_min_before_mm},
                  {"com_margin_min_after_mm", b.com_margin_min_after_mm},
                  {"zmp_margin_min_before_mm", b.zmp_margin_min_before_mm},
                  {"zmp_margin_min_after_mm", b.zmp_margin_min_after_mm}};
  json ratios = json::object();
  for (const auto& [name, ratio] : retarget.limbRatios()) ratios[name] = ratio;
  r["limb_ratios"] = ratios;
  ctx.retarget = std::move(r);
  writeMotionText(p, out);
}

// --- the table -----------------------------------------------------------------------------------

const std::vector<Format>& formatTable() {
  static const std::vector<Format> table = {
      {"mmm", "the seed's text format, MMM layout (52 + t)", readMmm, writeMmm},
      {"hmc", "the seed's text format, HMC layout (14 + t); read with f1, written by projection", readHmc, writeHmc},
      {"armar3", "the seed's text format, ARMAR-III layout (27 + t); written with f2, read with its inverse", readArmar3,
       writeArmar3},
      {"task6d", "hand poses 'x y z α β γ t' (mm, rad, ms); read with f3 (--side, --torso, --euler)", readTask6d, nullptr},
      {"kit", "KIT MMM XML (legacy, mm / rad / s); MMM joints by their KIT names", readKit, writeKit},
      {"bvh", "BVH; read through a skeleton mapping (--bvh-mapping, --bvh-unit), written with the MMM skeleton", readBvhAsMmm,
       writeBvh},
      // Further formats (c3d markers: `mmmsim fit`): one entry each here.
  };
  return table;
}

const Format& formatByName(const std::string& name, bool for_reading) {
  std::string known;
  for (const Format& f : formatTable()) {
    if ((for_reading ? bool(f.read) : bool(f.write))) known += (known.empty() ? "" : ", ") + f.name;
  }
  for (const Format& f : formatTable())
    if (f.name == name) {
      if (for_reading && !f.read) throw UsageError("format '" + name + "' cannot be read (readable: " + known + ")");
      if (!for_reading && !f.write) throw UsageError("format '" + name + "' cannot be written (writable: " + known + ")");
      return f;
    }
  throw UsageError("unknown format '" + name + "' (" + (for_reading ? "readable: " : "writable: ") + known + ")");
}

std::string formatHelp() {
  std::string s;
  for (const Format& f : formatTable()) s += "\n  " + f.name + ": " + f.description;
  for (const std::string& r : models::builtinRobotDefinitionNames())
    if (isRobotDefinitionTarget(r)) s += "\n  " + r + ": written only, by generic retargeting onto the robot of its definition (--robot-mjcf)";
  s += "\n  ROBOT.json: the same for a robot definition file";
  return s;
}

}  // namespace

void addConvertOptions(CLI::App* sub, ConvertOptions& o) {
  ConvertOptions* opt = &o;
  sub->add_option("--from", opt->from, "format of IN")->required();
  sub->add_option("--to", opt->to, "format of OUT")->required();
  sub->add_option("--side", opt->side, "task6d: which arm the hand poses belong to (left|right)")->capture_default_str();
  sub->add_option("--torso", opt->torso, "task6d: MMM motion giving the torso pose (1 frame, or one per hand pose); default standing");
  sub->add_option("--euler", opt->euler, "task6d: Euler sequence of the hand orientation (intrinsic)")->capture_default_str();
  sub->add_flag("--clamp", opt->clamp, "armar3: clamp joints to their ranges (every clamp is reported)");
  sub->add_option("--profile", opt->profile, "armar3: robot profile JSON overriding joint ranges");
  sub->add_option("--bvh-mapping", opt->bvh_mapping, "bvh: skeleton mapping: " + converters::builtinBvhMappingList() + " or a .json file (default: detect from the joint names)");
  sub->add_option("--bvh-unit", opt->bvh_unit, "bvh: length unit: auto, mm, cm, m, inch, cmu (default: the mapping's; written: cm)");
  sub->add_option("--robot-mjcf", opt->robot_mjcf, "--to a robot definition (g1, ROBOT.json): its MJCF (G1: scene.xml of ../shared/data/robots/unitree_g1)");
  sub->add_flag("--balance", opt->balance, "--to a robot definition: correct the pelvis path so that the CoM stays over the feet (robot_retarget README)");
  sub->add_option("--height", opt->height_m, fmt::format("MMM body height [m] (default: the input's, else {})", kDefaultBodyHeight_m))->check(CLI::Range(0.5, 2.5));
  sub->add_option("--mass", opt->mass_kg, "MMM body mass [kg] (default: the input's, else 70)")->check(CLI::Range(5.0, 300.0));
}

ConvertOutcome convertMotionFile(const ConvertOptions& o) {
  const ConvertOptions* opt = &o;
  const Format& from = formatByName(opt->from, true);
  const bool to_robot = isRobotDefinitionTarget(opt->to);
  static const Format robot_format{"", "", nullptr, writeRobotByDefinition};
  const Format& to = to_robot ? robot_format : formatByName(opt->to, false);
  const std::string to_name = to_robot ? opt->to : to.name;
  if (opt->balance && !to_robot) throw UsageError("--balance applies to --to a robot definition (g1 or a .json) only");
  if (!opt->robot_mjcf.empty() && !to_robot) throw UsageError("--robot-mjcf applies to --to a robot definition (g1 or a .json) only");
  std::vector<fs::path> inputs{opt->input};
  if (!opt->robot_mjcf.empty()) inputs.push_back(opt->robot_mjcf);
  if (!opt->torso.empty()) inputs.push_back(opt->torso);
  if (!opt->profile.empty()) inputs.push_back(opt->profile);
  ensureNotAnInput(opt->output, inputs);
  if (!opt->flags.empty()) {
    ensureNotAnInput(opt->flags, inputs);
    if (fs::path(opt->flags) == fs::path(opt->output)) throw UsageError("--flags and OUT name the same file");
  }
  if (from.name != "task6d" && (!opt->torso.empty() || opt->side != "right" || opt->euler != "ZYX"))
    throw UsageError("--side, --torso and --euler apply to --from task6d only");
  if (opt->clamp && to.name != "armar3") throw UsageError("--clamp applies to --to armar3 only");
  if ((!opt->bvh_mapping.empty() || !opt->bvh_unit.empty()) && from.name != "bvh" && to.name != "bvh")
    throw UsageError("--bvh-mapping and --bvh-unit apply to bvh files only");

  ConvertContext ctx(*opt);
  const Motion mmm = from.read(opt->input, ctx);
  to.write(mmm, opt->output, ctx);

  ConvertOutcome r;
  r.frames = mmm.frameCount();
  r.marked = static_cast<int>(ctx.marked_frames.size());
  r.clamped = ctx.clamp_count;
  r.warnings = std::move(ctx.warnings);
  json& j = r.flags;
  j["input"] = opt->input;
  j["output"] = opt->output;
  j["from"] = from.name;
  j["to"] = to_name;
  j["stages"] = ctx.stages;
  j["frames"] = r.frames;
  j["marked_frames"] = r.marked;
  j["clamped_joints"] = ctx.clamp_count;
  j["frames_decided_by_continuity"] = ctx.continuity_choices;
  j["notes"] = ctx.notes;
  if (!ctx.retarget.is_null()) j["retarget"] = ctx.retarget;
  const int frames = r.frames, marked = r.marked;
  std::string chain;
  for (const std::string& s : ctx.stages) chain += (chain.empty() ? "" : "; ") + s;
  r.summary = fmt::format("{}: {} frames {} → {}{}{}: {} marked ({:.1f} %){}{}\n", opt->output, frames, from.name, to_name,
                           chain.empty() ? "" : " — ", chain, marked, frames ? 100.0 * marked / frames : 0.0,
                           ctx.clamp_count ? fmt::format(", {} joint values clamped", ctx.clamp_count) : "",
                           opt->flags.empty() ? "" : fmt::format("; notes in {}", opt->flags));
  return r;
}

void registerConvert(CLI::App& app) {
  auto opt = std::make_shared<ConvertOptions>();
  CLI::App* sub = app.add_subcommand("convert", "Convert a motion between formats and models, through the MMM" + formatHelp());
  sub->add_option("IN", opt->input, "input motion")->required();
  sub->add_option("OUT", opt->output, "output motion (written atomically; never over an input)")->required();
  sub->add_option("--flags", opt->flags, "write per-frame notes (marked/clamped/unreachable frames) to this JSON file");
  addConvertOptions(sub, *opt);
  addCommand(app, sub, [opt] {
    const ConvertOutcome r = convertMotionFile(*opt);
    for (const std::string& w : r.warnings) std::cerr << "mmmsim: warning: " << w << "\n";
    if (!opt->flags.empty()) writeFileAtomically(opt->flags, r.flags.dump(2) + "\n");
    std::cout << r.summary;
    return 0;
  });
}

}  // namespace mmmsim::cli

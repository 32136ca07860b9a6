// mmmsim info FILE [--layout L] [--format auto|text|kit|bvh] [--json]: frames, duration, sample
// rate, per-joint range. KIT MMM XML and BVH files are shown as the MMM motion they convert to,
// with their own facts (KIT: height, mass, dropped joints; BVH: skeleton, frame time, mapping).
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/layout_names.hpp"
#include "mmmsim/converters/bvh.hpp"
#include "mmmsim/converters/bvh_mapping.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::cli {
using namespace mmmsim::converters;  // motion_io, layout_names

void registerInfo(CLI::App& app) {
  struct Options {
    std::string file;
    std::string layout = "mmm";
    std::string format = "auto";
    std::string bvh_mapping, bvh_unit;
    std::optional<double> height_m;
    bool json = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("info", "Summarise a motion file: frames, duration, rate, per-joint min/max");
  sub->add_option("FILE", opt->file, "motion: the seed's text format, KIT MMM XML (.xml) or BVH (.bvh)")->required();
  sub->add_option("--layout", opt->layout, "joint layout of a text file: mmm, hmc, armar3")->capture_default_str();
  sub->add_option("--format", opt->format, "file format: auto (by extension), text, kit, bvh")->capture_default_str();
  sub->add_option("--bvh-mapping", opt->bvh_mapping, "BVH skeleton mapping: " + converters::builtinBvhMappingList() + " or a .json file (default: detect from the joint names)");
  sub->add_option("--bvh-unit", opt->bvh_unit, "BVH length unit: auto, mm, cm, m, inch, cmu, unknown (default: the mapping's)");
  sub->add_option("--height", opt->height_m, "BVH: MMM body height in m (default: fitted to the BVH skeleton)");
  sub->add_flag("--json", opt->json, "print one JSON object instead of text");
  addCommand(app, sub, [opt] {
    const MotionFormat format = resolveMotionFormat(motionFormatByName(opt->format), opt->file);
    nlohmann::ordered_json extra = nlohmann::ordered_json::object();
    std::vector<std::string> facts;
    if (format == MotionFormat::Bvh) {
      const converters::BvhMotion bvh = converters::readBvh(opt->file);
      const converters::BvhSkeleton& sk = bvh.skeleton;
      extra["bvh"] = {{"joints", sk.jointCount()}, {"end_sites", sk.endSiteCount()}, {"channels", sk.channel_count},
                      {"frames", bvh.frameCount()}, {"frame_time_s", bvh.frame_time_s}, {"root", sk.joints[0].name}};
      facts.push_back(fmt::format("BVH: root {}, {} joints, {} End Sites, {} channels, {} frames, Frame Time {} s", sk.joints[0].name,
                                  sk.jointCount(), sk.endSiteCount(), sk.channel_count, bvh.frameCount(), bvh.frame_time_s));
      if (opt->bvh_mapping.empty()) {
        try {
          (void)converters::detectBvhMapping(sk, opt->file);
        } catch (const InputError& e) {
          // No mapping fits: show the BVH itself only.
          if (opt->json) {
            extra["file"] = opt->file;
            extra["format"] = "bvh";
            extra["mmm"] = nullptr;
            extra["note"] = e.what();
            std::cout << extra.dump(2) << "\n";
          } else {
            std::cout << opt->file << ": " << facts[0] << "\n  (" << e.what() << ")\n";
          }
          return 0;
        }
      }
    }
    FormatOptions io;
    io.layout = opt->layout;
    io.bvh_mapping = opt->bvh_mapping;
    io.bvh_unit = opt->bvh_unit;
    io.height_m = opt->height_m;
    const MotionRead read = readMotionAnyDetailed(opt->file, format, io);
    for (const std::string& w : read.warnings) std::cerr << "mmmsim: warning: " << w << "\n";
    if (format == MotionFormat::Kit) {
      extra["kit"] = {{"height_m", read.height_m ? nlohmann::ordered_json(*read.height_m) : nlohmann::ordered_json(nullptr)},
                      {"mass_kg", read.mass_kg ? nlohmann::ordered_json(*read.mass_kg) : nlohmann::ordered_json(nullptr)}};
      facts.push_back(fmt::format("KIT MMM XML: height {} m, mass {} kg", read.height_m ? fmt::format("{}", *read.height_m) : "?",
                                  read.mass_kg ? fmt::format("{}", *read.mass_kg) : "?"));
    }
    if (format == MotionFormat::Bvh) {
      extra["bvh"]["mapping"] = read.bvh_mapping;
      extra["bvh"]["mapping_detected"] = read.bvh_mapping_detected;
      if (read.height_m) extra["bvh"]["mmm_height_m"] = *read.height_m;
      facts.push_back(fmt::format("BVH → MMM: skeleton mapping '{}' ({}), MMM height {:.3f} m", read.bvh_mapping,
                                  read.bvh_mapping_detected ? "detected from the joint names" : "given", read.height_m.value_or(0.0)));
    }
    const LayoutPtr layout = read.motion.layout;
    const Motion& motion = read.motion;
    const TimingInfo timing = timingOf(motion);
    const auto mins = motion.frames.colwise().minCoeff();
    const auto maxs = motion.frames.colwise().maxCoeff();
    if (opt->json) {
      nlohmann::ordered_json j;
      j["file"] = opt->file;
      j["format"] = motionFormatName(format);
      j["layout"] = layout->name();
      j["frames"] = motion.frameCount();
      j["dof"] = layout->dof();
      j["duration_ms"] = timing.duration_ms;
      j["rate_hz"] = timing.rate_hz;
      j["regular"] = timing.regular;
      j["min_step_ms"] = timing.min_step_ms;
      j["max_step_ms"] = timing.max_step_ms;
      nlohmann::ordered_json joints = nlohmann::ordered_json::object();
      for (int i = 0; i < layout->dof(); ++i)
        joints[layout->componentName(i)] = {{"min", mins[i]}, {"max", maxs[i]}};
      j["joints"] = joints;
      for (auto it = extra.begin(); it != extra.end(); ++it) j[it.key()] = it.value();
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << fmt::format("{}: layout {} ({} DoF), {} frames, {:.3f} s, {:.3f} Hz ({})\n", opt->file, layout->name(),
                             layout->dof(), motion.frameCount(), timing.duration_ms / 1000.0, timing.rate_hz,
                             timing.regular ? "regular" : fmt::format("irregular: steps {}..{} ms", timing.min_step_ms, timing.max_step_ms));
    for (const std::string& f : facts) std::cout << "  " << f << "\n";
    for (int i = 0; i < layout->dof(); ++i) {
      const bool mm = layout->componentKind(i) == JointKind::Translation;
      std::cout << fmt::format("  {:<14} min {:>12.6g} max {:>12.6g} {}\n", layout->componentName(i), mins[i], maxs[i], mm ? "mm" : "rad");
    }
    return 0;
  });
}

}  // namespace mmmsim::cli

// mmmsim markers FILE.c3d [--frame N] [--json] [--subject NAME | --strip-prefixes]: rate, frame
// range, labels and the marker positions (mm) of one frame of a C3D file.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "mmmsim/converters/c3d.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::cli {

void registerMarkers(CLI::App& app) {
  struct Options {
    std::string file;
    long frame = -1;
    bool json = false;
    std::string subject;
    bool strip_prefixes = false;
  };
  auto opt = std::make_shared<Options>();
  CLI::App* sub = app.add_subcommand("markers", "Show a C3D file's rate, frame range, labels and the marker positions of one frame");
  sub->add_option("FILE", opt->file, "C3D file (Intel, DEC or MIPS; integer or float)")->required();
  sub->add_option("--frame", opt->frame, "C3D frame number (first_frame..last_frame, as stored in the file); default: the first frame");
  sub->add_flag("--json", opt->json, "print one JSON object instead of text");
  sub->add_option("--subject", opt->subject, "keep only this subject's markers (labels 'Subject:LABEL'), prefixes removed");
  sub->add_flag("--strip-prefixes", opt->strip_prefixes, "remove subject prefixes from every label");
  addCommand(app, sub, [opt] {
    if (!opt->subject.empty() && opt->strip_prefixes) throw UsageError("use either --subject or --strip-prefixes");
    c3d::Capture capture = c3d::readC3d(opt->file);
    for (const std::string& w : capture.warnings) std::cerr << "mmmsim: warning: " << opt->file << ": " << w << "\n";
    if (!opt->subject.empty()) capture = c3d::selectSubject(capture, opt->subject);
    if (opt->strip_prefixes) capture = c3d::stripSubjectPrefixes(capture);
    if (capture.frameCount() == 0) throw InputError(opt->file, 0, 0, "the file holds no frames");
    const long frame = opt->frame < 0 ? capture.first_frame : opt->frame;
    const auto index = capture.frameIndex(frame);
    if (!index)
      throw UsageError(fmt::format("--frame {} is outside the file's frames {}..{}", frame, capture.first_frame, capture.last_frame));

    if (opt->json) {
      nlohmann::ordered_json j;
      j["file"] = opt->file;
      j["rate_hz"] = capture.rate_hz;
      j["first_frame"] = capture.first_frame;
      j["last_frame"] = capture.last_frame;
      j["frame"] = frame;
      j["units"] = "mm";
      j["labels"] = capture.labels;
      nlohmann::ordered_json points = nlohmann::ordered_json::object();
      for (int p = 0; p < capture.pointCount(); ++p) {
        const auto p_mm = capture.positionMm(*index, p);
        points[capture.labels[static_cast<std::size_t>(p)]] = p_mm ? nlohmann::ordered_json{(*p_mm)[0], (*p_mm)[1], (*p_mm)[2]} : nlohmann::ordered_json();
      }
      j["points"] = points;
      std::cout << j.dump(2) << "\n";
      return 0;
    }
    std::cout << fmt::format("{}: {} Hz, frames {}..{} ({} frames), {} points, {} {} data, units {}\n", opt->file, capture.rate_hz,
                             capture.first_frame, capture.last_frame, capture.frameCount(), capture.pointCount(),
                             c3d::toString(capture.processor), c3d::toString(capture.storage), capture.units);
    std::cout << fmt::format("frame {} (positions in mm):\n", frame);
    for (int p = 0; p < capture.pointCount(); ++p) {
      const auto p_mm = capture.positionMm(*index, p);
      const std::string& label = capture.labels[static_cast<std::size_t>(p)];
      if (p_mm)
        std::cout << fmt::format("  {:<24} {:>11.3f} {:>11.3f} {:>11.3f}\n", label, (*p_mm)[0], (*p_mm)[1], (*p_mm)[2]);
      else
        std::cout << fmt::format("  {:<24} not seen\n", label);
    }
    return 0;
  });
}

}  // namespace mmmsim::cli

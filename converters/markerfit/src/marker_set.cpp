#include "mmmsim/converters/markerfit/marker_set.hpp"

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "embedded_markersets.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::markerfit {

MarkerSet parseMarkerSet(std::string_view text, const std::string& source) {
  MarkerSet set;
  set.name = source;
  std::set<std::string> seen;
  std::istringstream in{std::string(text)};
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    if (const auto hash = line.find('#'); hash != std::string::npos) line.erase(hash);
    std::istringstream fields(line);
    std::vector<std::string> f;
    for (std::string tok; fields >> tok;) f.push_back(tok);
    if (f.empty()) continue;
    if (f.size() < 3 || f.size() > 4)
      throw InputError(source, line_no, 1, "expected 'C3D_LABEL MODEL_SITE WEIGHT [init]', got " + std::to_string(f.size()) + " fields");
    MarkerMapping m;
    m.label = f[0];
    m.site = f[1];
    const std::size_t col = line.find(f[2]) + 1;
    try {
      std::size_t used = 0;
      m.weight = std::stod(f[2], &used);
      if (used != f[2].size()) throw std::invalid_argument("trailing");
    } catch (const std::exception&) {
      throw InputError(source, line_no, static_cast<int>(col), "weight '" + f[2] + "' is not a number");
    }
    if (!std::isfinite(m.weight) || m.weight <= 0)
      throw InputError(source, line_no, static_cast<int>(col), "weight must be a finite number > 0, got " + f[2]);
    if (f.size() == 4) {
      if (f[3] != "init") throw InputError(source, line_no, static_cast<int>(line.find(f[3]) + 1), "expected 'init' or nothing, got '" + f[3] + "'");
      m.init = true;
    }
    if (!seen.insert(m.label).second) throw InputError(source, line_no, 1, "label '" + m.label + "' is mapped twice");
    set.markers.push_back(std::move(m));
  }
  if (set.markers.empty()) throw InputError(source, 0, 0, "no markers in the marker-set file");
  return set;
}

std::vector<std::string> builtinMarkerSetNames() {
  std::vector<std::string> names;
  for (const auto& s : detail::embeddedMarkerSets()) names.emplace_back(s.name);
  return names;
}

MarkerSet loadMarkerSet(const std::string& name_or_path) {
  for (const auto& s : detail::embeddedMarkerSets()) {
    if (s.name == name_or_path) {
      MarkerSet set = parseMarkerSet(s.text, "markersets/" + std::string(s.name) + ".txt");
      set.name = std::string(s.name);
      return set;
    }
  }
  if (!std::filesystem::is_regular_file(name_or_path)) {
    std::string names;
    for (const auto& n : builtinMarkerSetNames()) names += (names.empty() ? "" : ", ") + n;
    throw UsageError("--markerset '" + name_or_path + "' is neither a built-in marker set (" + names + ") nor a file");
  }
  return parseMarkerSet(readWholeFile(name_or_path), name_or_path);
}

}  // namespace mmmsim::markerfit

// Reading motions for recognition and labelled directories (see labelled_set.hpp).
#include "mmmsim/recognition/labelled_set.hpp"

#include <nlohmann/json.hpp>

#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::recognition {

Motion readMotionForRecognition(const std::filesystem::path& path, const converters::FormatOptions& options) {
  if (options.layout != "mmm" && options.layout != "hmc")
    throw UsageError("recognition reads MMM motions (layout mmm) or tracker output (layout hmc, through f1), not layout '" +
                     options.layout + "'");
  Motion m = converters::readMotionAny(path, converters::MotionFormat::Auto, options);
  if (m.layout && m.layout->name() == hmcLayout()->name()) m = converters::hmcToMmm(m);
  if (!m.layout || m.layout->name() != mmmLayout()->name())
    throw InputError(path.string() + ": layout '" + (m.layout ? m.layout->name() : "none") + "' cannot be recognised (needs mmm or hmc)");
  if (m.frameCount() < 2)
    throw InputError(path.string() + ": " + std::to_string(m.frameCount()) + " frame(s); recognition needs at least 2");
  return m;
}

std::vector<LabelledMotion> readLabelledDirectory(const std::filesystem::path& dir, const converters::FormatOptions& options,
                                                  const std::filesystem::path& labels_file) {
  const std::filesystem::path labels_path = labels_file.empty() ? dir / "labels.json" : labels_file;
  if (!std::filesystem::exists(labels_path)) throw InputError(labels_path.string() + ": missing (a labelled directory needs labels.json: file → class)");
  nlohmann::json labels;
  try {
    labels = nlohmann::json::parse(readWholeFile(labels_path));
  } catch (const nlohmann::json::parse_error& e) {
    throw InputError(labels_path.string() + ": not valid JSON: " + e.what());
  }
  if (!labels.is_object() || labels.empty()) throw InputError(labels_path.string() + ": expected a non-empty object {\"file\": \"class\", …}");
  std::vector<LabelledMotion> out;
  for (const auto& [file, label] : labels.items()) {
    if (!label.is_string() || label.get<std::string>().empty())
      throw InputError(labels_path.string() + ": the class of '" + file + "' must be a non-empty string");
    const std::filesystem::path path = std::filesystem::path(file).is_absolute() ? std::filesystem::path(file) : dir / file;
    out.push_back({readMotionForRecognition(path, options), label.get<std::string>(), file});
  }
  return out;
}

}  // namespace mmmsim::recognition

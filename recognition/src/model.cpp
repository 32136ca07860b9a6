// Model options, canonical trajectories and the versioned JSON form (see model.hpp).
#include "mmmsim/recognition/model.hpp"

#include <algorithm>
#include <cmath>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::recognition {

using json = nlohmann::json;

Method methodByName(const std::string& name) {
  if (name == "dtw") return Method::DtwNearestNeighbour;
  if (name == "dba") return Method::DtwBarycentre;
  throw UsageError("unknown recognition method '" + name + "' (dtw: nearest neighbour, dba: barycentre per class)");
}

const char* methodName(Method method) { return method == Method::DtwNearestNeighbour ? "dtw" : "dba"; }

int RecognizerOptions::bandFrames() const { return std::max(1, static_cast<int>(std::lround(band * length))); }

std::vector<double> Model::dimWeights() const {
  double total = 0;
  for (double w : point_weights) total += w;
  std::vector<double> w;
  for (double p : point_weights)
    for (int c = 0; c < 3; ++c) w.push_back(total > 0 ? p / total : 0.0);
  return w;
}

FrameMatrix canonicalTrajectory(const FeatureSequence& features, const RecognizerOptions& options, bool* was_mirrored) {
  bool mirror = false;
  if (options.mirror_invariant) {
    // Spread (standard deviation over time, summed over x, y, z) of the left and of the right
    // points: the side that moves more becomes the right. Not the path length, which the tracker's
    // frame-to-frame jitter inflates on an arm that does not move.
    double left = 0, right = 0;
    const double n = features.frameCount();
    for (size_t k = 0; k < features.points.size(); ++k) {
      const char side = features.points[k][0];
      if (features.points[k].size() < 2 || features.points[k][1] != '_' || (side != 'l' && side != 'r')) continue;
      const auto p = features.values.middleCols<3>(3 * static_cast<Eigen::Index>(k));
      const Eigen::RowVector3d mean = p.colwise().sum() / n;
      const double spread = ((p.rowwise() - mean).array().square().colwise().sum() / n).sqrt().sum();
      (side == 'l' ? left : right) += spread;
    }
    mirror = left > right;
  }
  if (was_mirrored) *was_mirrored = mirror;
  return resampleFrames(mirror ? mirrored(features).values : features.values, options.length);
}

namespace {

double rounded(double v) { return std::round(v * 1e6) / 1e6; }

[[noreturn]] void bad(const std::string& source, const std::string& message) {
  throw InputError(source + ": " + message);
}

template <typename T>
T field(const json& j, const char* key, const std::string& source) {
  if (!j.contains(key)) bad(source, std::string("missing '") + key + "'");
  try {
    return j.at(key).get<T>();
  } catch (const json::exception& e) {
    bad(source, std::string("'") + key + "': " + e.what());
  }
}

}  // namespace

json modelToJson(const Model& model) {
  const RecognizerOptions& o = model.options;
  json j;
  j["format"] = "mmmsim-recognition-model";
  j["version"] = kModelVersion;
  j["method"] = methodName(o.method);
  j["length"] = o.length;
  j["band"] = o.band;
  j["mirror_invariant"] = o.mirror_invariant;
  j["dba_iterations"] = o.dba_iterations;
  j["features"] = {{"groups", o.features.groups}, {"rate_hz", o.features.rate_hz}, {"points", model.points},
                   {"weights", model.point_weights}};
  j["classes"] = model.classes;
  j["reject_score"] = model.reject_score;
  j["duration_s"] = {{"min", model.min_duration_s}, {"max", model.max_duration_s}};
  json templates = json::array();
  for (const Template& t : model.templates) {
    std::vector<double> values(static_cast<size_t>(t.values.size()));
    for (Eigen::Index i = 0; i < t.values.size(); ++i) values[static_cast<size_t>(i)] = rounded(t.values.data()[i]);
    templates.push_back({{"label", t.label}, {"source", t.source}, {"duration_s", t.duration_s}, {"values", values}});
  }
  j["templates"] = std::move(templates);
  return j;
}

Model modelFromJson(const json& j, const std::string& source) {
  if (!j.is_object() || !j.contains("format") || j["format"] != "mmmsim-recognition-model")
    bad(source, "not a recognition model (expected \"format\": \"mmmsim-recognition-model\")");
  const int version = field<int>(j, "version", source);
  if (version != kModelVersion)
    bad(source, "unsupported recognition model version " + std::to_string(version) + " (this build reads version " +
                    std::to_string(kModelVersion) + ")");
  Model m;
  RecognizerOptions& o = m.options;
  try {
    o.method = methodByName(field<std::string>(j, "method", source));
  } catch (const UsageError& e) {
    bad(source, e.what());
  }
  o.length = field<int>(j, "length", source);
  o.band = field<double>(j, "band", source);
  o.mirror_invariant = field<bool>(j, "mirror_invariant", source);
  o.dba_iterations = field<int>(j, "dba_iterations", source);
  if (o.length < 2 || o.length > 10000) bad(source, "length must be in [2, 10000]");
  if (!(o.band >= 0 && o.band <= 1)) bad(source, "band must be in [0, 1]");
  const json f = field<json>(j, "features", source);
  o.features.groups = field<std::vector<std::string>>(f, "groups", source);
  o.features.rate_hz = field<double>(f, "rate_hz", source);
  m.points = field<std::vector<std::string>>(f, "points", source);
  m.point_weights = field<std::vector<double>>(f, "weights", source);
  if (m.points.size() != m.point_weights.size()) bad(source, "features: points and weights differ in length");
  for (size_t k = 0; k < m.points.size(); ++k) o.features.weights[m.points[k]] = m.point_weights[k];
  try {
    const MmmToFeatures check(o.features);  // validates groups, rate and weights
    if (check.points() != m.points) bad(source, "features: the points do not match the groups");
  } catch (const UsageError& e) {
    bad(source, e.what());
  }
  m.classes = field<std::vector<std::string>>(j, "classes", source);
  m.reject_score = field<double>(j, "reject_score", source);
  const json d = field<json>(j, "duration_s", source);
  m.min_duration_s = field<double>(d, "min", source);
  m.max_duration_s = field<double>(d, "max", source);
  const json templates = field<json>(j, "templates", source);
  if (!templates.is_array() || templates.empty()) bad(source, "templates: expected a non-empty array");
  const Eigen::Index dims = 3 * static_cast<Eigen::Index>(m.points.size());
  for (size_t i = 0; i < templates.size(); ++i) {
    const std::string where = source + ": templates[" + std::to_string(i) + "]";
    Template t;
    t.label = field<std::string>(templates[i], "label", where);
    t.source = field<std::string>(templates[i], "source", where);
    t.duration_s = field<double>(templates[i], "duration_s", where);
    if (std::find(m.classes.begin(), m.classes.end(), t.label) == m.classes.end()) bad(where, "label '" + t.label + "' is not a class");
    const std::vector<double> values = field<std::vector<double>>(templates[i], "values", where);
    if (values.size() != static_cast<size_t>(o.length * dims))
      bad(where, "values: " + std::to_string(values.size()) + " numbers, expected length × dims = " + std::to_string(o.length * dims));
    t.values = Eigen::Map<const FrameMatrix>(values.data(), o.length, dims);
    if (!t.values.allFinite()) bad(where, "values: not finite");
    t.env = envelope(t.values, o.bandFrames());
    m.templates.push_back(std::move(t));
  }
  return m;
}

Model readModel(const std::filesystem::path& path) {
  const std::string text = readWholeFile(path);
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw InputError(path.string() + ": not valid JSON: " + e.what());
  }
  return modelFromJson(j, path.string());
}

void writeModel(const std::filesystem::path& path, const Model& model) { writeFileAtomically(path, modelToJson(model).dump() + "\n"); }

}  // namespace mmmsim::recognition

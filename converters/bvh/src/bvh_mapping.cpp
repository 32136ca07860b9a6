#include "mmmsim/converters/bvh_mapping.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "embedded_mappings.hpp"
#include "mmmsim/converters/bvh_fk.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/joint_layout.hpp"

namespace mmmsim::converters {
namespace {

using nlohmann::json;

template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(std::string_view(parts)), ...);
  return s;
}

// Line and column of a byte offset (1-based).
std::pair<int, int> lineColumn(std::string_view text, size_t byte) {
  int line = 1, col = 1;
  for (size_t i = 0; i < byte && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

// "+y" / "-z" / "y" → signed unit vector.
bool parseSignedAxis(const std::string& s, Eigen::Vector3d& out, Axis& axis) {
  if (s.empty() || s.size() > 2) return false;
  double sign = 1;
  char c = s.back();
  if (s.size() == 2) {
    if (s[0] == '-')
      sign = -1;
    else if (s[0] != '+')
      return false;
  }
  if (c < 'x' || c > 'z') {
    if (c < 'X' || c > 'Z') return false;
    c = static_cast<char>(c - 'X' + 'x');
  }
  axis = static_cast<Axis>(c - 'x');
  out = Eigen::Vector3d::Zero();
  out[c - 'x'] = sign;
  return true;
}

std::string stringField(const json& j, const char* key, const std::string& where, const std::string& source, bool required) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (required) throw InputError(source, 0, 0, cat(where, ": missing \"", key, "\""));
    return {};
  }
  if (!it->is_string()) throw InputError(source, 0, 0, cat(where, ": \"", key, "\" must be a string"));
  return it->get<std::string>();
}

void onlyKeys(const json& j, std::initializer_list<const char*> keys, const std::string& where, const std::string& source) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool known = false;
    for (const char* k : keys) known = known || it.key() == k;
    if (!known) throw InputError(source, 0, 0, cat(where, ": unknown key \"", it.key(), "\""));
  }
}

// A BVH point or its alternatives: "Name" or ["Name", "Other"], each with the mapping's prefix.
BvhNames namesField(const json& j, const char* key, const std::string& where, const std::string& source, bool required,
                    const std::string& prefix) {
  const auto it = j.find(key);
  if (it == j.end()) {
    if (required) throw InputError(source, 0, 0, cat(where, ": missing \"", key, "\""));
    return {};
  }
  const auto bad = [&] { return InputError(source, 0, 0, cat(where, ": \"", key, "\" must be a joint name or a non-empty list of them")); };
  BvhNames names;
  if (it->is_string()) {
    names.push_back(it->get<std::string>());
  } else if (it->is_array() && !it->empty()) {
    for (const json& n : *it) {
      if (!n.is_string()) throw bad();
      names.push_back(n.get<std::string>());
    }
  } else {
    throw bad();
  }
  for (std::string& n : names) {
    if (n.empty()) throw bad();
    n = prefix + n;
  }
  return names;
}

std::string joinNames(const BvhNames& names, const char* separator) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : separator) + n;
  return s;
}

// "extends": the built-in base's keys, replaced by the file's own (one level: bases extend nothing).
json withBase(const json& j, const std::string& source) {
  const auto it = j.find("extends");
  if (it == j.end()) return j;
  if (!it->is_string()) throw InputError(source, 0, 0, "mapping: \"extends\" must be the name of a built-in mapping");
  const std::string base_name = it->get<std::string>();
  for (const auto& [name, text] : detail::embeddedBvhMappings()) {
    if (name != base_name) continue;
    json merged = json::parse(text);
    if (merged.contains("extends")) throw InputError(source, 0, 0, cat("mapping: the base '", base_name, "' extends another mapping"));
    for (auto k = j.begin(); k != j.end(); ++k)
      if (k.key() != "extends") merged[k.key()] = k.value();
    return merged;
  }
  throw InputError(source, 0, 0, cat("mapping: \"extends\": no built-in mapping '", base_name, "'"));
}

}  // namespace

BvhSkeletonMapping parseBvhMapping(std::string_view text, const std::string& source) {
  json j;
  try {
    j = json::parse(text.begin(), text.end());
  } catch (const json::parse_error& e) {
    const auto [line, col] = lineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    throw InputError(source, line, col, cat("malformed JSON: ", e.what()));
  }
  if (!j.is_object()) throw InputError(source, 0, 0, "a skeleton mapping must be a JSON object");
  onlyKeys(j, {"name", "description", "units", "up", "forward", "prefix", "extends", "joints", "compare"}, "mapping", source);
  j = withBase(j, source);
  const std::string prefix = stringField(j, "prefix", "mapping", source, false);
  BvhSkeletonMapping m;
  m.source = source;
  m.name = stringField(j, "name", "mapping", source, true);
  m.description = stringField(j, "description", "mapping", source, false);
  const std::string units = stringField(j, "units", "mapping", source, false);
  if (!units.empty()) {
    try {
      m.unit = parseBvhUnit(units);
    } catch (const UsageError& e) {
      throw InputError(source, 0, 0, e.what());
    }
  }
  Eigen::Vector3d up, forward;
  Axis up_axis{}, forward_axis{};
  const std::string up_text = stringField(j, "up", "mapping", source, false);
  const std::string forward_text = stringField(j, "forward", "mapping", source, false);
  if (!parseSignedAxis(up_text.empty() ? "+y" : up_text, up, up_axis))
    throw InputError(source, 0, 0, cat("\"up\" must be an axis like \"+y\", found \"", up_text, "\""));
  if (!parseSignedAxis(forward_text.empty() ? "+z" : forward_text, forward, forward_axis))
    throw InputError(source, 0, 0, cat("\"forward\" must be an axis like \"+z\", found \"", forward_text, "\""));
  if (up_axis == forward_axis) throw InputError(source, 0, 0, "\"up\" and \"forward\" must be different axes");
  m.up_axis = up_axis;
  // Rows: the BVH directions of MMM x (right = forward × up), y (forward), z (up).
  m.R_mmm_bvh.row(0) = forward.cross(up).transpose();
  m.R_mmm_bvh.row(1) = forward.transpose();
  m.R_mmm_bvh.row(2) = up.transpose();

  const LayoutPtr& layout = mmmLayout();
  const auto joints = j.find("joints");
  if (joints == j.end() || !joints->is_array() || joints->empty())
    throw InputError(source, 0, 0, "mapping: \"joints\" must be a non-empty array");
  std::set<std::string> seen;
  for (size_t i = 0; i < joints->size(); ++i) {
    const json& e = (*joints)[i];
    const std::string where = cat("joints[", std::to_string(i), "]");
    if (!e.is_object()) throw InputError(source, 0, 0, cat(where, " must be an object"));
    onlyKeys(e, {"mmm", "bvh", "end", "align"}, where, source);
    BvhJointMap jm;
    jm.mmm = stringField(e, "mmm", where, source, true);
    jm.bvh = namesField(e, "bvh", where, source, true, prefix);
    jm.end = namesField(e, "end", where, source, false, prefix);
    const JointSpec* spec = layout->find(jm.mmm);
    if (!spec || spec->kind != JointKind::Rotation)
      throw InputError(source, 0, 0, cat(where, ": \"", jm.mmm, "\" is not a rotational MMM joint (RT, SB, VC7, P, VT6, LSC, LS, LE, LW, RSC, …, RA)"));
    if (!seen.insert(jm.mmm).second) throw InputError(source, 0, 0, cat(where, ": MMM joint ", jm.mmm, " mapped twice"));
    const std::string align = stringField(e, "align", where, source, false);
    if (align.empty())
      jm.align = jm.end.empty() ? BvhAlign::None : BvhAlign::Bone;
    else if (align == "bone")
      jm.align = BvhAlign::Bone;
    else if (align == "none")
      jm.align = BvhAlign::None;
    else
      throw InputError(source, 0, 0, cat(where, ": \"align\" must be \"bone\" or \"none\", found \"", align, "\""));
    if (jm.align == BvhAlign::Bone && jm.end.empty()) throw InputError(source, 0, 0, cat(where, ": \"align\": \"bone\" needs an \"end\""));
    m.joints.push_back(std::move(jm));
  }
  if (const auto compare = j.find("compare"); compare != j.end()) {
    if (!compare->is_array()) throw InputError(source, 0, 0, "mapping: \"compare\" must be an array");
    for (size_t i = 0; i < compare->size(); ++i) {
      const json& e = (*compare)[i];
      const std::string where = cat("compare[", std::to_string(i), "]");
      if (!e.is_object()) throw InputError(source, 0, 0, cat(where, " must be an object"));
      onlyKeys(e, {"name", "bvh", "mmm"}, where, source);
      m.compare.push_back({stringField(e, "name", where, source, true), namesField(e, "bvh", where, source, true, prefix),
                           stringField(e, "mmm", where, source, true)});
    }
  }
  return m;
}

BvhSkeletonMapping readBvhMapping(const std::filesystem::path& path) { return parseBvhMapping(readWholeFile(path), path.string()); }

std::vector<std::string> builtinBvhMappingNames() {
  std::vector<std::string> names;
  for (const auto& [name, text] : detail::embeddedBvhMappings()) names.push_back(name);
  return names;
}

std::string builtinBvhMappingList() { return joinNames(builtinBvhMappingNames(), ", "); }

BvhSkeletonMapping builtinBvhMapping(const std::string& name) {
  for (const auto& [n, text] : detail::embeddedBvhMappings())
    if (n == name) return parseBvhMapping(text, "builtin:" + n);
  throw UsageError(cat("unknown BVH skeleton mapping '", name, "' (built in: ", builtinBvhMappingList(), "; or give a .json path)"));
}

BvhSkeletonMapping bvhMappingByNameOrPath(const std::string& name_or_path) {
  for (const std::string& n : builtinBvhMappingNames())
    if (n == name_or_path) return builtinBvhMapping(n);
  return readBvhMapping(name_or_path);
}

namespace {
// Joint index and End Site index of one name ("Joint" or "Joint/End Site"); joint −1 when absent.
BvhPointRef findBvhPoint(const BvhSkeleton& skeleton, const std::string& point) {
  BvhPointRef ref;
  std::string joint = point;
  bool site = false;
  const size_t slash = point.rfind('/');
  if (slash != std::string::npos && point.substr(slash + 1) == "End Site") {
    joint = point.substr(0, slash);
    site = true;
  }
  ref.joint = skeleton.find(joint);
  if (ref.joint >= 0 && site) {
    ref.end_site = bvhEndSiteIndex(skeleton, ref.joint);
    if (ref.end_site < 0) ref.joint = -1;
  }
  return ref;
}
}  // namespace

std::vector<std::string> missingBvhPoints(const BvhSkeletonMapping& mapping, const BvhSkeleton& skeleton) {
  std::vector<std::string> missing;
  const auto check = [&](const BvhNames& names) {
    if (names.empty()) return;
    for (const std::string& n : names)
      if (findBvhPoint(skeleton, n).joint >= 0) return;
    std::string name = joinNames(names, "|");
    if (std::find(missing.begin(), missing.end(), name) == missing.end()) missing.push_back(std::move(name));
  };
  for (const BvhJointMap& jm : mapping.joints) {
    check(jm.bvh);
    check(jm.end);
  }
  for (const BvhPointPair& p : mapping.compare) check(p.bvh);
  return missing;
}

BvhSkeletonMapping detectBvhMapping(const BvhSkeleton& skeleton, const std::string& source) {
  std::string nearest;
  std::vector<std::string> nearest_missing;
  for (const char* name : {"mmm", "cmu", "threejs", "mixamo", "hips"}) {
    BvhSkeletonMapping m = builtinBvhMapping(name);
    std::vector<std::string> missing = missingBvhPoints(m, skeleton);
    if (missing.empty()) return m;
    if (nearest.empty() || missing.size() < nearest_missing.size()) {
      nearest = name;
      nearest_missing = std::move(missing);
    }
  }
  throw InputError(source, 0, 0, cat("no built-in skeleton mapping fits this BVH skeleton (root '",
                                     skeleton.joints.empty() ? std::string() : skeleton.joints[0].name, "'): the nearest, '",
                                     nearest, "', needs ", joinNames(nearest_missing, ", "),
                                     "; give a mapping file (see converters/bvh/mappings/)"));
}

BvhPointRef resolveBvhPoint(const BvhSkeleton& skeleton, const BvhNames& point, const std::string& mapping_source,
                            const std::string& bvh_source) {
  for (const std::string& n : point)
    if (const BvhPointRef ref = findBvhPoint(skeleton, n); ref.joint >= 0) return ref;
  std::string names;
  for (size_t i = 0; i < point.size(); ++i) names += cat(i == 0 ? "" : (i + 1 == point.size() ? " or " : ", "), "'", point[i], "'");
  throw InputError(mapping_source, 0, 0, cat("the mapping names BVH joint ", names, ", which ", bvh_source, " does not have"));
}

}  // namespace mmmsim::converters

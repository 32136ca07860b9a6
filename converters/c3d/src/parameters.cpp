#include <algorithm>
#include <cmath>
#include <limits>

#include "mmmsim/converters/c3d/parameters.hpp"

namespace mmmsim::c3d {

bool equalsIgnoreCase(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    auto up = [](char c) { return (c >= 'a' && c <= 'z') ? static_cast<char>(c - 'a' + 'A') : c; };
    if (up(a[i]) != up(b[i])) return false;
  }
  return true;
}

std::size_t Parameter::elementCount() const {
  std::size_t n = 1;
  for (int d : dims) n *= static_cast<std::size_t>(d);
  return n;
}

std::vector<std::string> Parameter::strings() const {
  std::vector<std::string> out;
  if (type != ParameterType::Char) return out;
  const std::size_t width = dims.empty() ? 1 : static_cast<std::size_t>(dims[0]);
  if (width == 0) return out;
  const std::size_t count = chars.size() / width;
  out.reserve(count);
  for (std::size_t i = 0; i < count; ++i) {
    std::string s = chars.substr(i * width, width);
    while (!s.empty() && (s.back() == ' ' || s.back() == '\0')) s.pop_back();
    out.push_back(std::move(s));
  }
  return out;
}

std::string Parameter::string() const {
  const auto all = strings();
  return all.empty() ? std::string() : all.front();
}

double Parameter::number(std::size_t i) const {
  if (type == ParameterType::Char || i >= numbers.size()) return std::numeric_limits<double>::quiet_NaN();
  return numbers[i];
}

long Parameter::unsigned16(std::size_t i) const {
  const double v = number(i);
  if (std::isnan(v)) return -1;
  const long n = std::lround(v);
  return type == ParameterType::Int16 && n < 0 ? n + 65536 : n;
}

Parameter Parameter::ofInt16(std::string group, std::string name, std::vector<int> values, bool scalar) {
  Parameter p;
  p.group = std::move(group);
  p.name = std::move(name);
  p.type = ParameterType::Int16;
  if (!(scalar && values.size() == 1)) p.dims = {static_cast<int>(values.size())};
  for (int v : values) p.numbers.push_back(v > 32767 ? v - 65536 : v);  // counts up to 65535 stored unsigned
  return p;
}

Parameter Parameter::ofFloat(std::string group, std::string name, std::vector<double> values, bool scalar) {
  Parameter p;
  p.group = std::move(group);
  p.name = std::move(name);
  p.type = ParameterType::Float;
  if (!(scalar && values.size() == 1)) p.dims = {static_cast<int>(values.size())};
  p.numbers = std::move(values);
  return p;
}

Parameter Parameter::ofStrings(std::string group, std::string name, const std::vector<std::string>& values) {
  Parameter p;
  p.group = std::move(group);
  p.name = std::move(name);
  p.type = ParameterType::Char;
  std::size_t width = 1;
  for (const auto& v : values) width = std::max(width, v.size());
  p.dims = {static_cast<int>(width), static_cast<int>(values.size())};
  for (const auto& v : values) p.chars += v + std::string(width - v.size(), ' ');
  return p;
}

Parameter Parameter::ofString(std::string group, std::string name, const std::string& value) {
  Parameter p;
  p.group = std::move(group);
  p.name = std::move(name);
  p.type = ParameterType::Char;
  p.dims = {static_cast<int>(value.size())};
  p.chars = value;
  return p;
}

const Parameter* ParameterSet::find(std::string_view key) const {
  const auto colon = key.find(':');
  if (colon == std::string_view::npos) return nullptr;
  return find(key.substr(0, colon), key.substr(colon + 1));
}

const Parameter* ParameterSet::find(std::string_view group, std::string_view name) const {
  for (const Parameter& p : parameters_)
    if (equalsIgnoreCase(p.group, group) && equalsIgnoreCase(p.name, name)) return &p;
  return nullptr;
}

const ParameterGroup* ParameterSet::findGroup(std::string_view group) const {
  for (const ParameterGroup& g : groups_)
    if (equalsIgnoreCase(g.name, group)) return &g;
  return nullptr;
}

ParameterGroup& ParameterSet::addGroup(const std::string& name, const std::string& description) {
  for (ParameterGroup& g : groups_)
    if (equalsIgnoreCase(g.name, name)) return g;
  groups_.push_back(ParameterGroup{name, description, false});
  return groups_.back();
}

Parameter& ParameterSet::set(Parameter parameter) {
  addGroup(parameter.group);
  for (Parameter& p : parameters_) {
    if (equalsIgnoreCase(p.group, parameter.group) && equalsIgnoreCase(p.name, parameter.name)) {
      // Keep the stored description and lock unless the new one brings its own.
      if (parameter.description.empty()) parameter.description = p.description;
      parameter.locked = parameter.locked || p.locked;
      p = std::move(parameter);
      return p;
    }
  }
  parameters_.push_back(std::move(parameter));
  return parameters_.back();
}

Parameter& ParameterSet::append(Parameter parameter) {
  parameters_.push_back(std::move(parameter));
  return parameters_.back();
}

bool ParameterSet::erase(std::string_view group, std::string_view name) {
  const auto it = std::find_if(parameters_.begin(), parameters_.end(), [&](const Parameter& p) {
    return equalsIgnoreCase(p.group, group) && equalsIgnoreCase(p.name, name);
  });
  if (it == parameters_.end()) return false;
  parameters_.erase(it);
  return true;
}

std::size_t ParameterSet::eraseIf(const std::function<bool(const Parameter&)>& drop) {
  const auto end = std::remove_if(parameters_.begin(), parameters_.end(), drop);
  const auto n = static_cast<std::size_t>(parameters_.end() - end);
  parameters_.erase(end, parameters_.end());
  return n;
}

std::vector<std::string> continuedStrings(const ParameterSet& set, std::string_view group, std::string_view base) {
  // One pass over the set (a chain looked up name by name would be quadratic on hostile files).
  std::vector<std::pair<long, const Parameter*>> parts;
  for (const Parameter& p : set.parameters()) {
    if (!equalsIgnoreCase(p.group, group) || p.name.size() < base.size() ||
        !equalsIgnoreCase(std::string_view(p.name).substr(0, base.size()), base))
      continue;
    const std::string_view suffix = std::string_view(p.name).substr(base.size());
    long k = 1;
    if (!suffix.empty()) {
      if (suffix.size() > 6 || suffix[0] == '0' || !std::all_of(suffix.begin(), suffix.end(), [](char c) { return c >= '0' && c <= '9'; }))
        continue;
      k = std::stol(std::string(suffix));
      if (k < 2) continue;
    }
    parts.emplace_back(k, &p);
  }
  std::stable_sort(parts.begin(), parts.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
  std::vector<std::string> out;
  long expected = 1;
  for (const auto& [k, p] : parts) {
    if (k < expected) continue;  // a repeated name: the first one counts
    if (k != expected) break;    // a gap ends the chain
    for (auto& s : p->strings()) out.push_back(std::move(s));
    ++expected;
  }
  return out;
}

}  // namespace mmmsim::c3d

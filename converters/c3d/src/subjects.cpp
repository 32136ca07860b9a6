#include <algorithm>
#include <cmath>
#include <set>
#include <unordered_set>

#include "mmmsim/converters/c3d/subjects.hpp"
#include "mmmsim/core/error.hpp"

namespace mmmsim::c3d {
namespace {

std::vector<SplitLabel> splitAll(const Capture& capture) {
  const auto prefixes = subjectPrefixes(capture);
  std::vector<SplitLabel> out;
  out.reserve(capture.labels.size());
  if (prefixes.size() <= 8) {
    for (const auto& label : capture.labels) out.push_back(splitLabel(label, prefixes));
    return out;
  }
  // Many prefixes (hostile files): look the label's own prefixes up by length instead.
  const std::unordered_set<std::string> known(prefixes.begin(), prefixes.end());
  std::set<std::size_t, std::greater<>> lengths;
  for (const auto& p : prefixes) lengths.insert(p.size());
  for (const auto& label : capture.labels) {
    SplitLabel split{"", label};
    for (std::size_t n : lengths) {
      if (n > label.size() || !known.count(label.substr(0, n))) continue;
      split.subject = label.substr(0, n);
      if (split.subject.back() == ':') split.subject.pop_back();
      split.marker = label.substr(n);
      break;
    }
    out.push_back(std::move(split));
  }
  return out;
}

/// The capture with only the points in `keep` (ascending), relabelled with `labels`.
Capture subset(const Capture& capture, const std::vector<int>& keep, std::vector<std::string> labels) {
  Capture out;
  out.source = capture.source;
  out.processor = capture.processor;
  out.storage = capture.storage;
  out.point_scale = capture.point_scale;
  out.units = capture.units;
  out.mm_per_unit = capture.mm_per_unit;
  out.rate_hz = capture.rate_hz;
  out.first_frame = capture.first_frame;
  out.last_frame = capture.last_frame;
  out.max_interpolation_gap = capture.max_interpolation_gap;
  out.analog_channels = capture.analog_channels;
  out.analog_samples_per_frame = capture.analog_samples_per_frame;
  out.parameters = capture.parameters;
  out.labels = std::move(labels);
  const long frames = capture.frameCount();
  out.samples.reserve(static_cast<std::size_t>(frames) * keep.size());
  for (long f = 0; f < frames; ++f)
    for (int p : keep) out.samples.push_back(capture.sample(f, p));
  return out;
}

}  // namespace

std::vector<std::string> subjectPrefixes(const Capture& capture) {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  const Parameter* uses = capture.parameters.find("SUBJECTS", "USES_PREFIXES");
  const Parameter* stored = capture.parameters.find("SUBJECTS", "LABEL_PREFIXES");
  if (uses && std::lround(uses->number(0)) == 1 && stored) {
    for (auto& p : stored->strings())
      if (!p.empty() && seen.insert(p).second) out.push_back(std::move(p));
    if (!out.empty()) return out;
  }
  for (const auto& label : capture.labels) {
    const auto colon = label.find(':');
    if (colon == std::string::npos || colon == 0) continue;
    std::string prefix = label.substr(0, colon + 1);
    if (seen.insert(prefix).second) out.push_back(std::move(prefix));
  }
  return out;
}

SplitLabel splitLabel(std::string_view label, const std::vector<std::string>& prefixes) {
  if (prefixes.empty()) {
    const auto colon = label.find(':');
    if (colon == std::string_view::npos || colon == 0) return {"", std::string(label)};
    return {std::string(label.substr(0, colon)), std::string(label.substr(colon + 1))};
  }
  const std::string* best = nullptr;
  for (const auto& p : prefixes)
    if (label.substr(0, p.size()) == p && (!best || p.size() > best->size())) best = &p;
  if (!best) return {"", std::string(label)};
  std::string subject = *best;
  if (!subject.empty() && subject.back() == ':') subject.pop_back();
  return {subject, std::string(label.substr(best->size()))};
}

std::vector<std::string> subjectNames(const Capture& capture) {
  std::vector<std::string> out;
  std::unordered_set<std::string> seen;
  for (auto& s : splitAll(capture))
    if (seen.insert(s.subject).second) out.push_back(std::move(s.subject));
  return out;
}

Capture selectSubject(const Capture& capture, std::string_view subject) {
  const auto split = splitAll(capture);
  std::vector<int> keep;
  std::vector<std::string> labels;
  for (std::size_t i = 0; i < split.size(); ++i) {
    if (split[i].subject != subject) continue;
    keep.push_back(static_cast<int>(i));
    labels.push_back(split[i].marker);
  }
  if (keep.empty()) {
    std::string names;
    for (const auto& n : subjectNames(capture)) names += (names.empty() ? "" : ", ") + (n.empty() ? std::string("(no prefix)") : n);
    throw UsageError(capture.source + ": no points of subject '" + std::string(subject) + "'; the subjects are: " + names);
  }
  return subset(capture, keep, std::move(labels));
}

Capture stripSubjectPrefixes(const Capture& capture) {
  const auto split = splitAll(capture);
  std::vector<int> keep;
  std::vector<std::string> labels;
  std::set<std::string> seen;
  for (std::size_t i = 0; i < split.size(); ++i) {
    if (!seen.insert(split[i].marker).second)
      throw UsageError(capture.source + ": removing the subject prefixes makes the label '" + split[i].marker +
                       "' appear twice; select one subject instead");
    keep.push_back(static_cast<int>(i));
    labels.push_back(split[i].marker);
  }
  return subset(capture, keep, std::move(labels));
}

}  // namespace mmmsim::c3d

#pragma once
// Subject prefixes in point labels ("Daphnee:ASISr"): splitting, selecting one subject and
// stripping prefixes.
#include <string>
#include <string_view>
#include <vector>

#include "mmmsim/converters/c3d/capture.hpp"

namespace mmmsim::c3d {

struct SplitLabel {
  std::string subject;  ///< "" when the label has no prefix
  std::string marker;
};

/// The prefixes this capture uses: SUBJECTS:LABEL_PREFIXES when SUBJECTS:USES_PREFIXES is set
/// and the list is not blank, otherwise every distinct "Name:" found before the first ':' of a label.
/// Each ends in ':'.
std::vector<std::string> subjectPrefixes(const Capture& capture);

/// Splits at the longest matching prefix from `prefixes` (each ending in ':'); with an empty
/// list, at the first ':'.
SplitLabel splitLabel(std::string_view label, const std::vector<std::string>& prefixes = {});

/// Subject names in order of first appearance ("" for labels without a prefix).
std::vector<std::string> subjectNames(const Capture& capture);

/// A copy holding only the points of `subject` (case-sensitive, without the ':'), labels without
/// the prefix. Throws UsageError naming the subjects there are when none matches.
Capture selectSubject(const Capture& capture, std::string_view subject);

/// A copy with every prefix removed. Throws UsageError when that would make two labels equal
/// (two subjects with the same marker names: select one instead).
Capture stripSubjectPrefixes(const Capture& capture);

}  // namespace mmmsim::c3d

#pragma once
// Marker-set mapping files: which C3D label is fitted to which site of the MMM model, with
// which weight, and which markers take part in the rigid initialisation (pelvis/torso).
// Text format, one marker per line: `C3D_LABEL MODEL_SITE WEIGHT [init]`; '#' starts a comment.
// The sets shipped in converters/markerfit/markersets/ (cmu, kit) are embedded at build time.
#include <string>
#include <string_view>
#include <vector>

namespace mmmsim::markerfit {

struct MarkerMapping {
  std::string label;    ///< C3D label (without subject prefix)
  std::string site;     ///< MMM model site name, e.g. "cmu_LFWT"
  double weight = 1.0;  ///< weight of the squared residual (> 0)
  bool init = false;    ///< used by the rigid (Kabsch) root initialisation
};

struct MarkerSet {
  std::string name;  ///< "cmu", "kit" or the file path
  std::vector<MarkerMapping> markers;
};

/// Parses a mapping file's text. Throws InputError("source:line:col: …") on a malformed line,
/// a non-positive or non-finite weight, a duplicate label, or a file without markers.
MarkerSet parseMarkerSet(std::string_view text, const std::string& source);

/// Names of the embedded sets ("cmu", "kit").
std::vector<std::string> builtinMarkerSetNames();

/// An embedded set by name, or else a mapping file by path. Throws UsageError when `name_or_path`
/// is neither (listing the embedded names), InputError when the file is malformed.
MarkerSet loadMarkerSet(const std::string& name_or_path);

}  // namespace mmmsim::markerfit

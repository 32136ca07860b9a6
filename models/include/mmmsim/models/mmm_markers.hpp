#pragma once
// Virtual marker sets of the MMM model: the KIT set (53 markers; offsets from the KIT reference
// model file mmm.xml, encoded here as data) and the CMU 41-marker set of the CMU captures.
// Each marker is placed relative to a reference point of the MMM model: the centre of joint
// `ref_body` plus `extra_mm`, carried by that joint's body (Attach::Self) or by its parent
// (Attach::Parent, e.g. a marker on the upper arm placed relative to the elbow). All numbers are
// millimetres at H = 1000 mm in world-aligned zero-pose axes and scale with H.
#include <string>
#include <vector>

#include <Eigen/Core>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

struct MarkerDef {
  enum class Attach { Self, Parent };
  std::string label;     ///< marker label, e.g. "LSHO" (site name: "kit_LSHO" / "cmu_LSHO")
  std::string kit_node;  ///< KIT model node that carries the marker (KIT set), or a note (CMU)
  std::string ref_body;  ///< MMM body whose joint centre is the reference point
  Attach attach = Attach::Self;
  Eigen::Vector3d extra_mm;   ///< reference point = joint centre + extra [mm at H = 1000]
  Eigen::Vector3d offset_mm;  ///< marker = reference point + offset [mm at H = 1000]
};

/// The 53 KIT markers in the order of mmm.xml.
const std::vector<MarkerDef>& kitMarkers();
/// The 41 markers of the CMU full-body set (cmu_01_01.c3d labels, without RBAC-1).
const std::vector<MarkerDef>& cmuMarkers();

/// Adds "kit_<label>" and "cmu_<label>" sites to the MMM bodies (names "root", "BP", ...).
/// Throws std::invalid_argument if a reference body is missing.
void addMmmMarkerSites(std::vector<BodyDesc>& bodies, double height_m);

}  // namespace mmmsim::models

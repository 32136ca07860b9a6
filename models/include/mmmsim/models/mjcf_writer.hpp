#pragma once
// The one MJCF writer (tinyxml2) for any ModelDescription. Output conventions:
// <compiler angle="radian" autolimits="true"/>, metres, explicit <inertial> per body, joints of
// one body in the order listed (a multi-DoF joint = several hinges in one body), visual geoms in
// group 1 with contype = conaffinity = 0, collision geoms in group 0, sites in the group of their
// SiteKind, contact excludes as <contact><exclude body1 body2/>. Numbers are written in their
// shortest round-trip form, so the same description always gives identical bytes.
// MuJoCo 2.2.2 rejects a joint range with lo = hi: such a locked joint (the KIT model's LSCx and
// RSCx, 0..0) is written with the range widened by 1e-6 on each side.
#include <filesystem>
#include <string>

#include "mmmsim/models/model_description.hpp"

namespace mmmsim::models {

/// MJCF text of the description (UTF-8, ends with a newline).
std::string writeMjcf(const ModelDescription& description);
/// Writes the MJCF atomically (temporary file + rename).
void writeMjcfFile(const std::filesystem::path& path, const ModelDescription& description);

}  // namespace mmmsim::models

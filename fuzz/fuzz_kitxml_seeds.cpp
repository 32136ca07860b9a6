// Small seeds for fuzz_kitxml: the shared KIT-ML motion cut to its first 3 frames, and a short MMM
// motion written by the KIT writer (with the sternoclavicular joints, without dropped joints).
// Usage: fuzz_kitxml_seeds SHARED_DATA_DIR OUT_DIR
#include <cmath>
#include <filesystem>
#include <iostream>

#include "mmmsim/converters/kit_mmm.hpp"
#include "mmmsim/converters/kit_xml.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace mmmsim::converters;
  if (argc != 3) {
    std::cerr << "usage: fuzz_kitxml_seeds SHARED_DATA_DIR OUT_DIR\n";
    return 2;
  }
  const fs::path out = argv[2];
  fs::create_directories(out);
  KitMotion kit = readKitXml(fs::path(argv[1]) / "external" / "mmm" / "kitml_00001_mmm.xml");
  const int n = 3;
  kit.timesteps_s.resize(n);
  kit.root_position_mm.conservativeResize(n, 3);
  kit.root_rotation_rad.conservativeResize(n, 3);
  kit.joint_position_rad.conservativeResize(n, kit.jointCount());
  kit.joint_velocity.conservativeResize(n, kit.jointCount());
  kit.joint_acceleration.conservativeResize(n, kit.jointCount());
  writeKitXml(out / "kitml_00001_3frames.xml", kit);
  mmmsim::Motion m(mmmsim::mmmLayout(), 2);
  for (int f = 0; f < 2; ++f) {
    m.timestamps_ms[f] = 10.0 * f;
    for (int i = 0; i < m.dof(); ++i) m.frames(f, i) = 0.1 * std::sin(f + i);
  }
  writeMmmAsKit(out / "mmm_written.xml", m);
  std::cout << "fuzz_kitxml_seeds: 2 seeds in " << out << "\n";
  return 0;
}

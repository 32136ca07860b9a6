// Small seeds for fuzz_bvh: the shared BVH files cut to their first 3 frames, each with LF, CRLF
// and CR line ends, and a short MMM motion written by the MMM → BVH writer.
// Usage: fuzz_bvh_seeds SHARED_DATA_DIR OUT_DIR
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "mmmsim/converters/mmm_to_bvh.hpp"

namespace {
std::string firstFrames(const std::string& text, int frames) {
  std::string lf;
  for (size_t i = 0; i < text.size(); ++i)
    if (text[i] != '\r') lf += text[i];
  const size_t motion = lf.find("MOTION");
  if (motion == std::string::npos) return lf;
  std::istringstream in(lf.substr(motion));
  std::string line, out = lf.substr(0, motion);
  int n = 0;
  while (std::getline(in, line)) {
    if (line.rfind("Frames:", 0) == 0) line = "Frames: " + std::to_string(frames);
    out += line + "\n";
    if (line.rfind("Frame Time", 0) == 0) break;
  }
  while (n < frames && std::getline(in, line)) out += line + "\n", ++n;
  return out;
}
std::string withEol(const std::string& lf, const std::string& eol) {
  std::string out;
  for (char c : lf) out += c == '\n' ? eol : std::string(1, c);
  return out;
}
}  // namespace

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  if (argc != 3) {
    std::cerr << "usage: fuzz_bvh_seeds SHARED_DATA_DIR OUT_DIR\n";
    return 2;
  }
  const fs::path in = fs::path(argv[1]) / "external" / "bvh", out = argv[2];
  fs::create_directories(out);
  int written = 0;
  for (const auto& entry : fs::directory_iterator(in)) {
    if (entry.path().extension() != ".bvh") continue;
    std::ifstream file(entry.path(), std::ios::binary);
    std::stringstream buffer;
    buffer << file.rdbuf();
    const std::string small = firstFrames(buffer.str(), 3);
    int k = 0;
    for (const char* eol : {"\n", "\r\n", "\r"}) {
      std::ofstream(out / (entry.path().stem().string() + "_3frames_" + std::to_string(k++) + ".bvh"), std::ios::binary) << withEol(small, eol);
      ++written;
    }
  }
  mmmsim::Motion m(mmmsim::mmmLayout(), 3);
  for (int f = 0; f < 3; ++f) {
    m.timestamps_ms[f] = 10.0 * f;
    for (int i = 0; i < m.dof(); ++i) m.frames(f, i) = 0.1 * std::sin(f + i);
    m.frames(f, 2) = 930;
  }
  std::ofstream(out / "mmm_written.bvh", std::ios::binary) << mmmsim::converters::formatMmmAsBvh(m).text;
  std::cout << "fuzz_bvh_seeds: " << written + 1 << " seeds in " << out << "\n";
  return 0;
}

// Small seeds for fuzz_c3d: the first frames of every shared C3D file, written in all six
// encodings (3 processor types x integer/float), with and without analog channels.
// Usage: fuzz_c3d_seeds SHARED_DATA_DIR OUT_DIR
#include <filesystem>
#include <iostream>

#include "mmmsim/converters/c3d.hpp"

int main(int argc, char** argv) {
  namespace fs = std::filesystem;
  using namespace mmmsim::c3d;
  if (argc != 3) {
    std::cerr << "usage: fuzz_c3d_seeds SHARED_DATA_DIR OUT_DIR\n";
    return 2;
  }
  const fs::path in = fs::path(argv[1]) / "external" / "c3d", out = argv[2];
  fs::create_directories(out);
  int written = 0;
  for (const auto& entry : fs::directory_iterator(in)) {
    if (entry.path().extension() != ".c3d") continue;
    Capture c = readC3d(entry.path());
    const long frames = std::min<long>(c.frameCount(), 4);
    const int points = std::min(c.pointCount(), 12);
    Capture small = c;
    small.last_frame = small.first_frame + frames - 1;
    small.labels.resize(static_cast<std::size_t>(points));
    small.samples.clear();
    for (long f = 0; f < frames; ++f)
      for (int p = 0; p < points; ++p) small.samples.push_back(c.sample(f, p));
    for (Processor processor : {Processor::Intel, Processor::Dec, Processor::Mips})
      for (Storage storage : {Storage::Integer, Storage::Float})
        for (int analog : {0, 2}) {
          const std::string name = entry.path().stem().string() + "_" + toString(processor) + "_" + toString(storage) + (analog ? "_analog" : "") + ".c3d";
          writeC3d(out / name, small, {processor, storage, 0.0, analog, 3});
          ++written;
        }
  }
  std::cout << "fuzz_c3d_seeds: wrote " << written << " seeds to " << out.string() << "\n";
  return written > 0 ? 0 : 1;
}

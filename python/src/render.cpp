// render_stereo and track: the stereo sequence renderer (sim/render) and the markerless tracker
// (tracker/), as `mmmsim render` and `mmmsim track` call them.
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <cstdlib>
#include <cstring>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "mmmsim/converters/f1_hmc.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/render/sequence_renderer.hpp"
#include "mmmsim/render/stereo_scenario.hpp"
#include "mmmsim/tracker/evaluation.hpp"
#include "mmmsim/tracker/sequence.hpp"
#include "py_motion.hpp"

namespace mmmsim::python {
namespace {

namespace fs = std::filesystem;

/// The images of one camera as a frames × height × width × 3 uint8 array (RGB).
py::array_t<uint8_t> loadImages(const std::vector<fs::path>& files) {
  std::vector<cv::Mat> images;
  for (const fs::path& f : files) {
    cv::Mat bgr = cv::imread(f.string(), cv::IMREAD_COLOR);
    if (bgr.empty()) throw InputError(f.string(), 0, 0, "cannot decode the image");
    cv::Mat rgb;
    cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
    images.push_back(std::move(rgb));
  }
  const py::ssize_t h = images.empty() ? 0 : images[0].rows, w = images.empty() ? 0 : images[0].cols;
  py::array_t<uint8_t> out({static_cast<py::ssize_t>(images.size()), h, w, py::ssize_t{3}});
  for (size_t i = 0; i < images.size(); ++i) {
    if (images[i].rows != h || images[i].cols != w || !images[i].isContinuous())
      throw InputError(files[i].string(), 0, 0, "image size differs from the first frame's");
    std::memcpy(out.mutable_data(static_cast<py::ssize_t>(i)), images[i].data, static_cast<size_t>(h * w * 3));
  }
  return out;
}

/// A fresh folder under the system's temporary directory.
fs::path temporaryFolder() {
  std::string pattern = (fs::temp_directory_path() / "mmmsim_render_XXXXXX").string();
  if (!mkdtemp(pattern.data())) throw std::runtime_error("cannot create a temporary folder in " + fs::temp_directory_path().string());
  return pattern;
}

py::tuple renderStereo(const fs::path& scenario_path, int frames, std::uint64_t seed, const std::string& gl,
                       const std::optional<fs::path>& out_dir) {
  const fs::path dir = out_dir ? *out_dir : temporaryFolder();
  struct Cleanup {  // the temporary folder goes on every path; a folder the caller named stays
    fs::path dir;
    ~Cleanup() {
      std::error_code ec;
      if (!dir.empty()) fs::remove_all(dir, ec);
    }
  } cleanup{out_dir ? fs::path() : dir};
  {
    py::gil_scoped_release release;
    const render::StereoScenario scenario = render::loadStereoScenario(scenario_path);
    render::SequenceOptions options;
    options.out_dir = dir;
    options.frames = frames;
    options.seed = seed;
    options.backend = render::parseGlBackend(gl);
    options.progress = ProgressBar::Mode::Never;
    options.to_hmc = [](const Motion& mmm_world) { return converters::mmmToHmc(mmm_world, converters::HmcRanges{}); };
    render::renderSequence(scenario, options);
  }
  const tracker::StereoSequence seq = tracker::openStereoSequence(dir);
  py::array_t<uint8_t> left = loadImages(seq.left), right = loadImages(seq.right);
  PyMotionPtr truth = wrap(readMotionText(dir / "groundtruth" / "mmm.txt", mmmLayout()), scenario_path.string());
  return py::make_tuple(left, right, truth);
}

PyMotionPtr track(const fs::path& dir, int particles, int layers, bool ik, std::uint64_t seed, int threads, std::optional<double> height_m,
                  int frames) {
  tracker::TrackRun run;
  {
    py::gil_scoped_release release;
    const tracker::StereoSequence seq = tracker::openStereoSequence(dir);
    tracker::RunOptions o;
    if (particles > 0) o.tracker.particles = particles;
    if (layers > 0) o.tracker.layers = layers;
    o.tracker.ik_sampling = ik;
    o.tracker.seed = seed;
    o.tracker.threads = threads;
    if (height_m) o.tracker.height_m = *height_m;
    o.max_frames = frames;
    run = tracker::trackSequence(seq, o);
  }
  return wrap(std::move(run.hmc), dir.string());
}

}  // namespace

void bindRender(py::module_& m) {
  m.def("render_stereo", &renderStereo, py::arg("scenario"), py::kw_only(), py::arg("frames") = 0, py::arg("seed") = std::uint64_t{0},
        py::arg("gl") = "auto", py::arg("out_dir") = py::none());
  m.def("track", &track, py::arg("sequence_dir"), py::kw_only(), py::arg("particles") = 0, py::arg("layers") = 0, py::arg("ik") = true,
        py::arg("seed") = std::uint64_t{1}, py::arg("threads") = 2, py::arg("height_m") = py::none(), py::arg("frames") = 0);
}

}  // namespace mmmsim::python

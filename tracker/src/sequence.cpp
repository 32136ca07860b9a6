#include "mmmsim/tracker/sequence.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <sstream>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"

namespace mmmsim::tracker {

namespace fs = std::filesystem;

const char* truthPointName(int point) {
  static const char* names[kTruthPointCount] = {"head",        "left_shoulder", "right_shoulder", "left_elbow", "right_elbow",
                                                "left_wrist",  "right_wrist",   "left_hand",      "right_hand"};
  return point >= 0 && point < kTruthPointCount ? names[point] : "?";
}

namespace {

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

double parseNumber(const std::string& s, const std::string& file, int line, int column) {
  double v = 0;
  const char* b = s.data();
  const char* e = s.data() + s.size();
  const auto r = std::from_chars(b, e, v);
  if (r.ec != std::errc() || r.ptr != e || !std::isfinite(v))
    throw InputError(file, line, column, "expected a finite number, got '" + s + "'");
  return v;
}

std::string formatFrame(const std::string& pattern, int i) {
  char buf[512];
  std::snprintf(buf, sizeof buf, pattern.c_str(), i);
  return buf;
}

std::vector<fs::path> sortedPngs(const fs::path& dir) {
  std::vector<fs::path> files;
  if (!fs::is_directory(dir)) return files;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.is_regular_file() && e.path().extension() == ".png") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

std::vector<TruthFrame> parseTruthPoints(const std::string& csv, int frames, const std::string& file) {
  std::vector<TruthFrame> out(static_cast<size_t>(frames));
  std::vector<std::array<bool, kTruthPointCount>> seen(static_cast<size_t>(frames));
  std::stringstream in(csv);
  std::string line;
  int line_no = 0;
  int col_frame = -1, col_point = -1, col_x = -1;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const std::vector<std::string> cells = splitCsv(line);
    if (col_frame < 0) {
      for (int c = 0; c < static_cast<int>(cells.size()); ++c) {
        if (cells[c] == "frame") col_frame = c;
        if (cells[c] == "point") col_point = c;
        if (cells[c] == "x_world_mm") col_x = c;
      }
      if (col_frame < 0 || col_point < 0 || col_x < 0)
        throw InputError(file, line_no, 1, "header must name the columns frame, point, x_world_mm, y_world_mm, z_world_mm");
      continue;
    }
    if (static_cast<int>(cells.size()) < col_x + 3) throw InputError(file, line_no, 1, "too few columns");
    const double f = parseNumber(cells[col_frame], file, line_no, col_frame + 1);
    const int frame = static_cast<int>(f);
    if (frame != f || frame < 0 || frame >= frames)
      throw InputError(file, line_no, col_frame + 1, "frame " + cells[col_frame] + " outside 0.." + std::to_string(frames - 1));
    int point = -1;
    for (int p = 0; p < kTruthPointCount; ++p)
      if (cells[col_point] == truthPointName(p)) point = p;
    if (point < 0) continue;  // points the tracker does not score
    Eigen::Vector3d p_mm;
    for (int k = 0; k < 3; ++k) p_mm[k] = parseNumber(cells[col_x + k], file, line_no, col_x + k + 1);
    out[static_cast<size_t>(frame)][static_cast<size_t>(point)] = 1e-3 * p_mm;
    seen[static_cast<size_t>(frame)][static_cast<size_t>(point)] = true;
  }
  if (col_frame < 0) throw InputError(file, 0, 0, "empty file");
  for (int f = 0; f < frames; ++f)
    for (int p = 0; p < kTruthPointCount; ++p)
      if (!seen[static_cast<size_t>(f)][static_cast<size_t>(p)])
        throw InputError(file, 0, 0, std::string("no row for point ") + truthPointName(p) + " in frame " + std::to_string(f));
  return out;
}

cv::Mat readSequenceImage(const fs::path& path) {
  cv::Mat img = cv::imread(path.string(), cv::IMREAD_COLOR);
  if (img.empty()) throw InputError(path.string(), 0, 0, "cannot be read as an image");
  return img;
}

StereoSequence openStereoSequence(const fs::path& dir) {
  if (!fs::is_directory(dir)) throw InputError(dir.string(), 0, 0, "not a directory");
  StereoSequence s;
  s.dir = dir;
  s.rig = readStereoCalibration(dir / "calibration.yml");
  const fs::path meta = dir / "sequence.json";
  int frames = -1;
  if (fs::exists(meta)) {
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(readWholeFile(meta));
    } catch (const nlohmann::json::parse_error& e) {
      throw InputError(meta.string(), 0, 0, std::string("not JSON: ") + e.what());
    }
    try {
      frames = j.at("frames").get<int>();
      s.rate_hz = j.value("rate_hz", 30.0);
      const std::string lp = j.value("left", std::string("left/%06d.png")), rp = j.value("right", std::string("right/%06d.png"));
      for (int i = 0; i < frames; ++i) {
        s.left.push_back(dir / formatFrame(lp, i));
        s.right.push_back(dir / formatFrame(rp, i));
      }
      if (j.contains("subject_height_m")) s.subject_height_m = j["subject_height_m"].get<double>();
    } catch (const nlohmann::json::exception& e) {
      throw InputError(meta.string(), 0, 0, std::string("bad entry: ") + e.what());
    }
    if (frames < 0) throw InputError(meta.string(), 0, 0, "negative frame count");
    for (int i = 0; i < frames; ++i) {
      if (!fs::exists(s.left[static_cast<size_t>(i)])) throw InputError(s.left[static_cast<size_t>(i)].string(), 0, 0, "image missing");
      if (!fs::exists(s.right[static_cast<size_t>(i)])) throw InputError(s.right[static_cast<size_t>(i)].string(), 0, 0, "image missing");
    }
  } else {
    s.left = sortedPngs(dir / "left");
    s.right = sortedPngs(dir / "right");
    if (s.left.size() != s.right.size())
      throw InputError(dir.string(), 0, 0, std::to_string(s.left.size()) + " left but " + std::to_string(s.right.size()) + " right images");
    frames = static_cast<int>(s.left.size());
  }
  if (frames == 0) throw InputError(dir.string(), 0, 0, "no stereo images");
  if (!(s.rate_hz > 0)) throw InputError(meta.string(), 0, 0, "rate_hz must be positive");
  for (int i = 0; i < frames; ++i) s.timestamps_ms.push_back(1000.0 * i / s.rate_hz);

  const fs::path points = dir / "groundtruth" / "points.csv";
  if (fs::exists(points)) s.truth = parseTruthPoints(readWholeFile(points), frames, points.string());
  const fs::path hmc = dir / "groundtruth" / "hmc.txt";
  if (fs::exists(hmc)) {
    s.truth_hmc = readMotionText(hmc, hmcLayout());
    if (s.truth_hmc->frameCount() != frames)
      throw InputError(hmc.string(), 0, 0, std::to_string(s.truth_hmc->frameCount()) + " frames, the sequence has " + std::to_string(frames));
    s.timestamps_ms = s.truth_hmc->timestamps_ms;
  }
  return s;
}

}  // namespace mmmsim::tracker

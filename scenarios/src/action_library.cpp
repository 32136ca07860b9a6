// The labelled action library for recognition (see action_library.hpp).
#include "mmmsim/scenarios/action_library.hpp"

#include <algorithm>
#include <cmath>
#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/recognition/mmm_mirror.hpp"
#include "mmmsim/scenarios/runner.hpp"
#include "mmmsim/scenarios/scenario.hpp"

namespace mmmsim::scenarios {

std::vector<Action> loadActions(const std::vector<std::filesystem::path>& dirs) {
  std::vector<Action> actions;
  for (const auto& dir : dirs)
    for (const auto& file : scenarioFiles(dir)) {
      const Scenario s = loadScenario(file, mmmLayout());
      if (s.keyframes.empty()) throw InputError(file.string() + ": an action needs keyframes, not a motion file");
      for (const Action& a : actions)
        if (a.name == s.name) throw InputError(file.string() + ": action '" + s.name + "' is given twice");
      actions.push_back({s.name, resolveKeyframes(mmmLayout(), s.keyframes, file.string())});
    }
  std::sort(actions.begin(), actions.end(), [](const Action& a, const Action& b) { return a.name < b.name; });
  return actions;
}

Motion actionVariant(const Action& action, const ActionVariation& v, std::mt19937_64& rng) {
  const LayoutPtr& layout = mmmLayout();
  const int tz = layout->at("tRT").offset + 2;
  const Eigen::VectorXd& rest = action.keyframes.front().q;
  std::vector<Keyframe> keys;
  const double t0 = action.keyframes.front().t_ms;
  keys.push_back({0.0, rest});
  for (const Keyframe& k : action.keyframes)
    keys.push_back({1000.0 * v.rest_before_s + (k.t_ms - t0) / v.speed + 1.0, rest + v.amplitude * (k.q - rest)});
  keys.push_back({keys.back().t_ms + 1000.0 * v.rest_after_s + 1.0, keys.back().q});
  for (Keyframe& k : keys) k.q[tz] = 1000.0 * models::MmmSegmentFractions::kRootHeight * v.height_m;
  Motion m = synthesizeMinJerk(layout, keys, v.rate_hz, LastSample::LastKeyframe);
  if (v.noise_rad > 0) {
    std::normal_distribution<double> noise(0.0, v.noise_rad);
    for (int i = 0; i < m.frameCount(); ++i)
      for (int c = 0; c < m.dof(); ++c)
        if (layout->componentKind(c) == JointKind::Rotation) m.frames(i, c) += noise(rng);
  }
  return v.mirrored ? recognition::mirrorMmm(m) : m;
}

std::vector<LibraryItem> generateActionLibrary(const std::vector<Action>& actions, const LibraryOptions& o) {
  if (o.per_class < 1) throw UsageError("action library: at least one variant per class");
  std::mt19937_64 rng(o.seed);
  auto uniform = [&](double lo, double hi) { return std::uniform_real_distribution<double>(lo, hi)(rng); };
  std::vector<LibraryItem> items;
  for (const Action& a : actions)
    for (int k = 0; k < o.per_class; ++k) {
      ActionVariation v;
      v.height_m = uniform(o.height_min_m, o.height_max_m);
      v.speed = uniform(o.speed_min, o.speed_max);
      v.amplitude = uniform(o.amplitude_min, o.amplitude_max);
      v.mirrored = uniform(0, 1) < 0.5;
      v.noise_rad = uniform(0, o.noise_max_rad);
      v.rest_before_s = uniform(0, o.rest_max_s);
      v.rest_after_s = uniform(0, o.rest_max_s);
      v.rate_hz = o.rate_hz;
      items.push_back({fmt::format("{}_{:03d}.txt", a.name, k), a.name, v, actionVariant(a, v, rng)});
    }
  return items;
}

void writeActionLibrary(const std::vector<LibraryItem>& items, const LibraryOptions& o, const std::filesystem::path& dir) {
  std::filesystem::create_directories(dir);
  std::vector<std::pair<std::filesystem::path, std::string>> files;
  nlohmann::ordered_json labels, variations;
  for (const LibraryItem& item : items) {
    Motion rounded = item.motion;
    rounded.frames = (rounded.frames.array() * 1e6).round() / 1e6;
    files.emplace_back(dir / item.file, formatMotionText(rounded));
    labels[item.file] = item.label;
    const ActionVariation& v = item.variation;
    variations[item.file] = {{"label", item.label},         {"height_m", v.height_m},           {"speed", v.speed},
                             {"amplitude", v.amplitude},    {"mirrored", v.mirrored},           {"noise_rad", v.noise_rad},
                             {"rest_before_s", v.rest_before_s}, {"rest_after_s", v.rest_after_s}, {"rate_hz", v.rate_hz}};
  }
  files.emplace_back(dir / "labels.json", labels.dump(2) + "\n");
  nlohmann::ordered_json meta = {{"seed", o.seed}, {"per_class", o.per_class}, {"variants", variations}};
  files.emplace_back(dir / "variations.json", meta.dump(2) + "\n");
  writeFilesAtomically(files);
}

}  // namespace mmmsim::scenarios

// Recognition of one motion (pruned nearest template) and online segmentation (see recognizer.hpp).
#include "mmmsim/recognition/recognizer.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "mmmsim/core/error.hpp"

namespace mmmsim::recognition {
namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();
}

Recognizer::Recognizer(Model model) : model_(std::move(model)), features_(model_.options.features) {
  dim_weights_ = model_.dimWeights();
  for (Template& t : model_.templates) {
    if (t.env.upper.rows() != t.values.rows()) t.env = envelope(t.values, model_.options.bandFrames());
    class_of_template_.push_back(
        static_cast<int>(std::find(model_.classes.begin(), model_.classes.end(), t.label) - model_.classes.begin()));
  }
}

Recognition Recognizer::recognize(const Motion& mmm) const { return recognize(features_(mmm)); }

Recognition Recognizer::recognize(const FeatureSequence& features) const {
  bool mirrored = false;
  const FrameMatrix q = canonicalTrajectory(features, model_.options, &mirrored);
  return match(q, mirrored);
}

Recognition Recognizer::match(const FrameMatrix& q, bool mirrored) const {
  const int band = model_.options.bandFrames();
  const double* w = dim_weights_.data();
  // Lower bounds first, then exact DTW in increasing bound order, each abandoned once it cannot
  // change the best two classes: a template of class c matters only below min(best of c, the
  // second-best class value).
  const size_t n = model_.templates.size();
  std::vector<std::pair<double, size_t>> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = {lbKeogh(q, model_.templates[i].env, w, kInf), i};
  std::sort(order.begin(), order.end());
  std::vector<double> class_best(model_.classes.size(), kInf);
  std::vector<size_t> class_arg(model_.classes.size(), 0);
  double first = kInf, second = kInf;  // best two class values
  DtwScratch scratch;
  Recognition r;
  for (const auto& [lb, i] : order) {
    if (lb >= second) break;  // sorted: nothing later can enter the best two
    const size_t c = static_cast<size_t>(class_of_template_[i]);
    const double limit = std::min(class_best[c], second);
    if (lb >= limit) continue;
    const double d = dtw(q, model_.templates[i].values, band, w, limit, scratch);
    ++r.dtw_evaluated;
    if (d < class_best[c]) {
      class_best[c] = d;
      class_arg[c] = i;
      first = kInf, second = kInf;
      for (double v : class_best) {
        if (v < first) second = first, first = v;
        else if (v < second) second = v;
      }
    }
  }
  std::vector<size_t> ranking(class_best.size());
  std::iota(ranking.begin(), ranking.end(), 0);
  std::sort(ranking.begin(), ranking.end(), [&](size_t a, size_t b) { return class_best[a] < class_best[b]; });
  const double L = model_.options.length;
  r.label = model_.classes[ranking[0]];
  r.score = std::sqrt(class_best[ranking[0]] / L);
  r.nearest = model_.templates[class_arg[ranking[0]]].source;
  if (ranking.size() > 1 && std::isfinite(class_best[ranking[1]])) {
    r.runner_up = model_.classes[ranking[1]];
    r.runner_up_score = std::sqrt(class_best[ranking[1]] / L);
  }
  r.mirrored = mirrored;
  r.accepted = r.score <= model_.reject_score;
  return r;
}

std::vector<Segment> Recognizer::segment(const Motion& mmm, const OnlineOptions& options) const {
  if (!(options.step_s > 0)) throw UsageError("online: step must be > 0 s");
  if (options.window_lengths < 1) throw UsageError("online: at least one window length");
  const FeatureSequence all = features_(mmm);
  const double rate = all.rate_hz;
  const double lo_s = std::max(2.0 / rate, model_.min_duration_s), hi_s = std::max(lo_s, model_.max_duration_s);
  std::vector<int> lengths;  // window lengths in feature frames
  for (int k = 0; k < options.window_lengths; ++k) {
    const double s = options.window_lengths == 1 ? 0.5 : static_cast<double>(k) / (options.window_lengths - 1);
    const int frames = 1 + static_cast<int>(std::lround(lo_s * std::pow(hi_s / lo_s, s) * rate));
    if (frames <= all.frameCount() && (lengths.empty() || frames != lengths.back())) lengths.push_back(frames);
  }
  if (lengths.empty()) lengths.push_back(all.frameCount());
  const int step = std::max(1, static_cast<int>(std::lround(options.step_s * rate)));

  struct Candidate {
    int start, frames;
    Recognition r;
  };
  std::vector<Candidate> candidates;
  FeatureSequence window = all;
  for (int frames : lengths)
    for (int start = 0; start + frames <= all.frameCount(); start += step) {
      window.values = all.values.middleRows(start, frames);
      Recognition r = recognize(window);
      if (r.accepted) candidates.push_back({start, frames, std::move(r)});
    }
  std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.r.score < b.r.score; });
  std::vector<Candidate> kept;
  for (const Candidate& c : candidates) {
    bool clash = false;
    for (const Candidate& k : kept) {
      const int overlap = std::min(c.start + c.frames, k.start + k.frames) - std::max(c.start, k.start);
      if (overlap > options.max_overlap * std::min(c.frames, k.frames)) clash = true;
    }
    if (!clash) kept.push_back(c);
  }
  std::sort(kept.begin(), kept.end(), [](const Candidate& a, const Candidate& b) { return a.start < b.start; });
  std::vector<Segment> out;
  const double step_ms = 1000.0 / rate;
  for (const Candidate& c : kept)
    out.push_back({all.t0_ms + c.start * step_ms, all.t0_ms + (c.start + c.frames - 1) * step_ms, c.r.label, c.r.score});
  return out;
}

}  // namespace mmmsim::recognition

// Training: templates from labelled motions (nearest neighbour) or one DTW barycentre per class.
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "mmmsim/core/error.hpp"
#include "mmmsim/recognition/model.hpp"

namespace mmmsim::recognition {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

// DBA: each barycentre frame becomes the mean of the frames the warping paths assign to it.
FrameMatrix barycentre(const std::vector<const FrameMatrix*>& members, const RecognizerOptions& o, const double* w) {
  DtwScratch scratch;
  // Start from the medoid (least summed DTW to the others): deterministic, and already a real motion.
  size_t medoid = 0;
  double best = kInf;
  for (size_t a = 0; a < members.size(); ++a) {
    double sum = 0;
    for (size_t b = 0; b < members.size() && sum < best; ++b)
      if (a != b) sum += dtw(*members[a], *members[b], o.bandFrames(), w, kInf, scratch);
    if (sum < best) best = sum, medoid = a;
  }
  FrameMatrix average = *members[medoid];
  for (int it = 0; it < o.dba_iterations; ++it) {
    FrameMatrix sum = FrameMatrix::Zero(average.rows(), average.cols());
    Eigen::VectorXd count = Eigen::VectorXd::Zero(average.rows());
    for (const FrameMatrix* m : members)
      for (const auto& [i, j] : dtwPath(average, *m, o.bandFrames(), w)) {
        sum.row(i) += m->row(j);
        count[i] += 1;
      }
    for (Eigen::Index i = 0; i < average.rows(); ++i) average.row(i) = sum.row(i) / count[i];
  }
  return average;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

}  // namespace

Model train(const std::vector<LabelledMotion>& motions, const RecognizerOptions& options) {
  if (motions.empty()) throw InputError("recognize train: no labelled motions");
  if (options.length < 4) throw UsageError("recognize train: length must be at least 4 frames");
  if (!(options.band >= 0 && options.band <= 1)) throw UsageError("recognize train: band must be in [0, 1]");
  const MmmToFeatures features(options.features);
  Model model;
  model.options = options;
  model.points = features.points();
  model.point_weights = features.weights();
  const std::vector<double> w = model.dimWeights();
  const int band = options.bandFrames();

  std::vector<Template> examples;
  std::set<std::string> classes;
  model.min_duration_s = kInf;
  for (const LabelledMotion& m : motions) {
    if (m.label.empty()) throw InputError(m.source + ": empty class label");
    FeatureSequence f;
    try {
      f = features(m.motion);
    } catch (const InputError& e) {
      throw InputError(m.source + ": " + e.what());
    }
    Template t;
    t.label = m.label;
    t.source = m.source;
    t.duration_s = f.durationS();
    t.values = canonicalTrajectory(f, options);
    model.min_duration_s = std::min(model.min_duration_s, t.duration_s);
    model.max_duration_s = std::max(model.max_duration_s, t.duration_s);
    classes.insert(m.label);
    examples.push_back(std::move(t));
  }
  model.classes.assign(classes.begin(), classes.end());

  DtwScratch scratch;
  std::vector<double> in_class;  // scores of training motions against their own class
  if (options.method == Method::DtwNearestNeighbour) {
    model.templates = examples;
    for (size_t a = 0; a < examples.size(); ++a) {
      double best = kInf;
      for (size_t b = 0; b < examples.size(); ++b)
        if (a != b && examples[a].label == examples[b].label)
          best = std::min(best, dtw(examples[a].values, examples[b].values, band, w.data(), best, scratch));
      if (std::isfinite(best)) in_class.push_back(std::sqrt(best / options.length));
    }
  } else {
    for (const std::string& c : model.classes) {
      std::vector<const FrameMatrix*> members;
      double duration = 0;
      for (const Template& t : examples)
        if (t.label == c) members.push_back(&t.values), duration += t.duration_s;
      Template t;
      t.label = c;
      t.source = "barycentre of " + std::to_string(members.size());
      t.duration_s = duration / static_cast<double>(members.size());
      t.values = barycentre(members, options, w.data());
      for (const FrameMatrix* m : members) in_class.push_back(std::sqrt(dtw(*m, t.values, band, w.data(), kInf, scratch) / options.length));
      model.templates.push_back(std::move(t));
    }
  }
  for (Template& t : model.templates) t.env = envelope(t.values, band);
  // Online mode's "no action" threshold: well above what the training motions score against their class.
  model.reject_score = std::max(1e-3, 1.5 * percentile(in_class, 0.95));
  return model;
}

}  // namespace mmmsim::recognition

#pragma once
// Recognition with a trained model: one motion → the best class, its score and the runner-up;
// a long motion → labelled time intervals (sliding windows, online mode).
#include <string>
#include <vector>

#include "mmmsim/recognition/model.hpp"

namespace mmmsim::recognition {

/// Scores are weighted RMS point distances in body heights after warping (lower = closer).
struct Recognition {
  std::string label;
  double score = 0;
  std::string runner_up;       ///< best other class ("" with a one-class model)
  double runner_up_score = 0;
  std::string nearest;         ///< source of the nearest template
  bool mirrored = false;       ///< the motion was mirrored to its canonical side
  bool accepted = true;        ///< score ≤ the model's reject score
  int dtw_evaluated = 0;       ///< full DTW computations (the rest was pruned by LB_Keogh)
};

struct Segment {
  double t0_ms = 0, t1_ms = 0;
  std::string label;
  double score = 0;
};

struct OnlineOptions {
  double step_s = 0.25;        ///< window start step
  int window_lengths = 6;      ///< window durations between the model's min and max training duration (geometric)
  double max_overlap = 0.25;   ///< of the shorter interval, between two reported segments
};

class Recognizer {
 public:
  explicit Recognizer(Model model);
  const Model& model() const { return model_; }

  /// Throws InputError for a motion that is not MMM or has fewer than 2 frames.
  Recognition recognize(const Motion& mmm) const;
  /// The same for a feature sequence made with the model's feature options.
  Recognition recognize(const FeatureSequence& features) const;

  /// Online mode: windows of several durations slide over the motion; each is recognised, those
  /// within the reject score are candidates, and the best candidates that do not overlap are
  /// returned in time order.
  std::vector<Segment> segment(const Motion& mmm, const OnlineOptions& options = {}) const;

 private:
  Recognition match(const FrameMatrix& canonical, bool mirrored) const;
  Model model_;
  MmmToFeatures features_;
  std::vector<double> dim_weights_;
  std::vector<int> class_of_template_;
};

}  // namespace mmmsim::recognition

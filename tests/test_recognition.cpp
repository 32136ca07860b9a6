// Training, the versioned model JSON, pruned recognition and online segmentation.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "mmmsim/core/error.hpp"
#include "mmmsim/recognition/recognizer.hpp"
#include "mmmsim/scenarios/action_library.hpp"

namespace mmmsim::recognition {
namespace {

const std::vector<scenarios::Action>& actions() {
  static const std::vector<scenarios::Action> a =
      scenarios::loadActions({MMMSIM_SOURCE_DIR "/scenarios/data", MMMSIM_SOURCE_DIR "/scenarios/actions"});
  return a;
}

std::vector<LabelledMotion> library(std::uint64_t seed, int per_class) {
  scenarios::LibraryOptions o;
  o.seed = seed;
  o.per_class = per_class;
  std::vector<LabelledMotion> out;
  for (scenarios::LibraryItem& item : scenarios::generateActionLibrary(actions(), o)) out.push_back({item.motion, item.label, item.file});
  return out;
}

const Model& smallModel(Method method) {
  static const Model nn = [] { return train(library(11, 8), {}); }();
  static const Model dba = [] {
    RecognizerOptions o;
    o.method = Method::DtwBarycentre;
    return train(library(11, 8), o);
  }();
  return method == Method::DtwNearestNeighbour ? nn : dba;
}

TEST(Recognition, TheLibraryHasTheElevenActions) {
  std::vector<std::string> names;
  for (const scenarios::Action& a : actions()) names.push_back(a.name);
  EXPECT_EQ(names, (std::vector<std::string>{"arms_up", "bow", "clap", "drink", "fast_punch", "point", "reach_forward", "salute",
                                             "scratch_back", "touch_head", "wave"}));
  const Model& m = smallModel(Method::DtwNearestNeighbour);
  EXPECT_EQ(m.templates.size(), 88u);
  EXPECT_EQ(smallModel(Method::DtwBarycentre).templates.size(), 11u);
}

TEST(Recognition, PrunedSearchFindsTheExhaustiveBestTwoClasses) {
  const Model& model = smallModel(Method::DtwNearestNeighbour);
  const Recognizer recognizer(model);
  const std::vector<double> w = model.dimWeights();
  DtwScratch scratch;
  int pruned = 0;
  for (const LabelledMotion& m : library(12, 2)) {
    const Recognition r = recognizer.recognize(m.motion);
    bool mirrored = false;
    const FrameMatrix q = canonicalTrajectory(mmmToFeatures(m.motion, model.options.features), model.options, &mirrored);
    std::map<std::string, double> best;
    for (const Template& t : model.templates) {
      const double d = dtw(q, t.values, model.options.bandFrames(), w.data(), std::numeric_limits<double>::infinity(), scratch);
      if (!best.count(t.label) || d < best[t.label]) best[t.label] = d;
    }
    std::vector<std::pair<double, std::string>> ranked;
    for (const auto& [label, d] : best) ranked.emplace_back(d, label);
    std::sort(ranked.begin(), ranked.end());
    EXPECT_EQ(r.label, ranked[0].second);
    EXPECT_EQ(r.runner_up, ranked[1].second);
    EXPECT_NEAR(r.score, std::sqrt(ranked[0].first / model.options.length), 1e-12);
    EXPECT_NEAR(r.runner_up_score, std::sqrt(ranked[1].first / model.options.length), 1e-12);
    EXPECT_EQ(r.mirrored, mirrored);
    pruned += static_cast<int>(model.templates.size()) - r.dtw_evaluated;
  }
  EXPECT_GT(pruned, 0);  // LB_Keogh did skip templates
}

TEST(Recognition, BothMethodsRecogniseHeldOutVariants) {
  const std::vector<LabelledMotion> held_out = library(13, 2);
  for (Method method : {Method::DtwNearestNeighbour, Method::DtwBarycentre}) {
    const Recognizer recognizer(smallModel(method));
    int correct = 0;
    for (const LabelledMotion& m : held_out) correct += recognizer.recognize(m.motion).label == m.label;
    EXPECT_GE(correct, static_cast<int>(held_out.size()) - 2) << methodName(method);
  }
}

TEST(Recognition, ModelJsonRoundTripsAndChecksItsVersion) {
  const Model& model = smallModel(Method::DtwBarycentre);
  const nlohmann::json j = modelToJson(model);
  const Model back = modelFromJson(j, "m.json");
  EXPECT_EQ(back.classes, model.classes);
  ASSERT_EQ(back.templates.size(), model.templates.size());
  EXPECT_LT((back.templates[3].values - model.templates[3].values).cwiseAbs().maxCoeff(), 1e-6);
  const LabelledMotion probe = library(14, 1)[5];
  EXPECT_EQ(Recognizer(back).recognize(probe.motion).label, Recognizer(model).recognize(probe.motion).label);

  nlohmann::json v2 = j;
  v2["version"] = 2;
  try {
    modelFromJson(v2, "m.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("m.json: unsupported recognition model version 2"), std::string::npos) << e.what();
  }
  nlohmann::json bad = j;
  bad["templates"][0]["values"].erase(0);
  EXPECT_THROW(modelFromJson(bad, "m.json"), InputError);
  bad = j;
  bad["format"] = "something";
  EXPECT_THROW(modelFromJson(bad, "m.json"), InputError);
}

TEST(Recognition, OnlineModeLabelsTheActionsOfALongMotionInOrder) {
  // bow, then wave, then clap, one after another with rests between.
  std::mt19937_64 rng(15);
  Motion all;
  double t0 = 0;
  std::vector<std::pair<double, double>> truth;
  for (const char* name : {"bow", "wave", "clap"}) {
    const auto a = std::find_if(actions().begin(), actions().end(), [&](const scenarios::Action& x) { return x.name == name; });
    scenarios::ActionVariation v;
    v.rest_before_s = 1.0;
    v.noise_rad = 0.01;
    const Motion m = scenarios::actionVariant(*a, v, rng);
    if (!all.layout) all = Motion(m.layout, 0);
    const int n = all.frameCount();
    all.frames.conservativeResize(n + m.frameCount(), m.dof());
    all.frames.bottomRows(m.frameCount()) = m.frames;
    for (double t : m.timestamps_ms) all.timestamps_ms.push_back(t0 + t);
    truth.emplace_back(t0 + 1000, t0 + m.timestamps_ms.back());
    t0 += m.timestamps_ms.back() + 1000.0 / 30;
  }
  const std::vector<Segment> segments = Recognizer(smallModel(Method::DtwNearestNeighbour)).segment(all);
  ASSERT_EQ(segments.size(), 3u);
  const char* expected[] = {"bow", "wave", "clap"};
  for (size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(segments[i].label, expected[i]);
    // Most of the segment lies inside the action.
    const double overlap = std::min(segments[i].t1_ms, truth[i].second) - std::max(segments[i].t0_ms, truth[i].first);
    EXPECT_GT(overlap, 0.7 * (segments[i].t1_ms - segments[i].t0_ms)) << i;
  }
}

TEST(Recognition, TrainingRejectsBadInput) {
  EXPECT_THROW(train({}, {}), InputError);
  Motion one(mmmLayout(), 1);
  one.timestamps_ms = {0};
  EXPECT_THROW(train({{one, "x", "one.txt"}}, {}), InputError);
  RecognizerOptions o;
  o.length = 2;
  EXPECT_THROW(train(library(1, 1), o), UsageError);
}

}  // namespace
}  // namespace mmmsim::recognition

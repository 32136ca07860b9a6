// Acceptance: the default model built with mmmsim recognises the eight check scenarios' own
// motions, time-warped (0.8× and 1.3× their duration), at 0.9× amplitude and with 0.02 rad noise,
// by their scenario names; through the library and through `mmmsim recognize` without --model.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "mmmsim/core/motion_text.hpp"
#include "mmmsim/recognition/labelled_set.hpp"
#include "mmmsim/recognition/recognizer.hpp"
#include "mmmsim/scenarios/action_library.hpp"

namespace mmmsim::recognition {
namespace {

const std::filesystem::path kDefaultModel = std::filesystem::path(MMMSIM_CLI).parent_path() / "recognition_default_model.json";

TEST(RecognitionAcceptance, DefaultModelRecognisesTheCheckScenariosWarpedScaledAndNoisy) {
  const std::vector<scenarios::Action> checks = scenarios::loadActions({MMMSIM_SOURCE_DIR "/scenarios/data"});
  ASSERT_EQ(checks.size(), 8u);
  ASSERT_TRUE(std::filesystem::exists(kDefaultModel)) << kDefaultModel;
  const Recognizer recognizer(readModel(kDefaultModel));
  std::mt19937_64 rng(20);
  test::TempDir tmp("mmmsim_recognition_acceptance");
  for (const scenarios::Action& a : checks)
    for (double warp : {0.8, 1.3}) {
      scenarios::ActionVariation v;
      v.speed = 1.0 / warp;
      v.amplitude = 0.9;
      v.noise_rad = 0.02;
      v.rate_hz = 100;  // the scenarios' own rate
      const Motion m = scenarios::actionVariant(a, v, rng);
      const Recognition r = recognizer.recognize(m);
      EXPECT_EQ(r.label, a.name) << "warp " << warp << ": runner-up " << r.runner_up << " " << r.runner_up_score << " vs " << r.score;
      EXPECT_LT(r.score, r.runner_up_score);
      if (warp == 0.8 && a.name == "wave") {
        // The same through the CLI with its default model (one run: the CLI takes ~0.5 s to start).
        const std::string file = tmp / (a.name + ".txt");
        writeMotionText(file, m);
        const test::CliResult cli = test::runCli("recognize " + file + " --json");
        ASSERT_EQ(cli.exit_code, 0) << cli.err;
        EXPECT_EQ(nlohmann::json::parse(cli.out)["class"], a.name);
      }
    }
}

TEST(RecognitionAcceptance, RealCapturesOfOtherActionsAreRejectedByTheDefaultModel) {
  // The captures of others, labelled by what they show (recognition/data/external_labels.json):
  // two walks and a pirouette, none of the library's eleven actions. Each scores far above the
  // model's reject score, and online mode finds no action in them.
  const Recognizer recognizer(readModel(kDefaultModel));
  const std::vector<LabelledMotion> real = readLabelledDirectory(MMMSIM_SHARED_DIR "/data/external", {},
                                                                 MMMSIM_SOURCE_DIR "/recognition/data/external_labels.json");
  ASSERT_EQ(real.size(), 3u);
  for (const LabelledMotion& m : real) {
    const Recognition r = recognizer.recognize(m.motion);
    EXPECT_FALSE(r.accepted) << m.source << ": " << r.label << " " << r.score;
    EXPECT_GT(r.score, 3 * recognizer.model().reject_score) << m.source;
    EXPECT_TRUE(recognizer.segment(m.motion).empty()) << m.source;
  }
}

}  // namespace
}  // namespace mmmsim::recognition

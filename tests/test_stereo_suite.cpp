// The generated tracker evaluation suite: deterministic per seed, inside its ranges, the asked
// share of captured motion, and every scene a valid stereo scenario that sim/render reads (with
// the real captures read through converters/motion_io, as `mmmsim render` does).
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/render/stereo_scenario.hpp"
#include "mmmsim/scenarios/stereo_suite.hpp"

namespace mmmsim::scenarios {
namespace {
namespace fs = std::filesystem;

const fs::path kExternal = fs::path(MMMSIM_SHARED_DIR) / "data/external";

SuiteOptions options(int count, std::uint64_t seed) {
  SuiteOptions o;
  o.count = count;
  o.seed = seed;
  o.captures = {{kExternal / "mmm/kitml_00001_mmm.xml", "kitml_00001", 3.77, 0.68},
                {kExternal / "bvh/cmu_131_01.bvh", "cmu_131_01", 8.27, 1.5}};
  o.keyframe_scenes = keyframeScenesIn(fs::path(MMMSIM_SOURCE_DIR) / "scenarios/stereo");
  return o;
}

std::string dumpAll(const std::vector<SuiteScene>& scenes) {
  std::string s;
  for (const auto& x : scenes) s += x.scenario.dump();
  return s;
}

TEST(StereoSuite, TheSameSeedGivesTheSameScenesAndAnotherSeedOthers) {
  EXPECT_EQ(dumpAll(drawStereoSuite(options(30, 5))), dumpAll(drawStereoSuite(options(30, 5))));
  EXPECT_NE(dumpAll(drawStereoSuite(options(30, 5))), dumpAll(drawStereoSuite(options(30, 6))));
}

TEST(StereoSuite, DrawsInsideTheRangesWithTheAskedShareOfCapturedMotion) {
  const SuiteOptions o = options(300, 17);
  const std::vector<SuiteScene> scenes = drawStereoSuite(o);
  ASSERT_EQ(scenes.size(), 300u);
  int real = 0, short_sleeves = 0, skin_like_shirts = 0;
  double darkest = 1, lightest = 0, noise_max = 0;
  std::set<std::string> names, textures;
  for (const auto& s : scenes) {
    const auto& subject = s.scenario["subject"];
    const double h = subject["height_m"], y = subject["y_m"], yaw = subject["yaw_deg"];
    EXPECT_GE(h, 1.50 - 1e-9);
    EXPECT_LE(h, 2.00 + 1e-9);
    EXPECT_LE(std::abs(yaw - 180), 25 + 1e-9);
    const bool is_real = s.motion_source.rfind("capture:", 0) == 0;
    real += is_real;
    const double extra = !is_real ? 0 : s.motion_source == "capture:kitml_00001" ? 0.68 : 1.5;
    EXPECT_GE(y, 1.8 + extra - 1e-3) << s.name;
    EXPECT_LE(y, std::max(3.2, 1.8 + extra) + 1e-3) << s.name;
    if (is_real) {
      const auto& m = s.scenario["motion"];
      EXPECT_GT(double(m["end_s"]) - double(m["start_s"]), 2.9);
      EXPECT_LE(double(m["end_s"]), s.motion_source == "capture:kitml_00001" ? 3.77 : 8.27);
    }
    const double skin = subject["skin_rgb"][0];
    darkest = std::min(darkest, skin), lightest = std::max(lightest, skin);
    double shirt_distance = 0;
    for (int k = 0; k < 3; ++k) shirt_distance = std::max(shirt_distance, std::abs(double(subject["shirt_rgb"][k]) - double(subject["skin_rgb"][k])));
    skin_like_shirts += shirt_distance <= 0.05 + 1e-9;
    short_sleeves += subject["sleeves"] == "short";
    textures.insert(subject["shirt_texture"]);
    const double noise = s.scenario["scene"]["noise_sigma"];
    EXPECT_GE(noise, 0);
    noise_max = std::max(noise_max, noise);
    names.insert(s.name);
  }
  EXPECT_EQ(real, 150);              // exactly round(0.5 · 300)
  EXPECT_EQ(names.size(), 300u);     // unique names
  EXPECT_LT(darkest, 0.40);          // skin from dark …
  EXPECT_GT(lightest, 0.90);         // … to light
  EXPECT_GT(skin_like_shirts, 20);   // ~15 % shirts in skin colour
  EXPECT_GT(short_sleeves, 80);      // ~40 %
  EXPECT_EQ(textures.size(), 3u);
  EXPECT_GT(noise_max, 4.5);
  EXPECT_LE(noise_max, 5.0);
}

TEST(StereoSuite, EveryDrawnSceneIsAStereoScenarioTheRendererReads) {
  const render::MotionFileReader any = [](const fs::path& p) {
    converters::MotionRead r = converters::readMotionAnyDetailed(p, converters::MotionFormat::Auto);
    return render::MotionFileContent{std::move(r.motion), r.height_m};
  };
  for (const auto& s : drawStereoSuite(options(24, 3))) {
    const render::StereoScenario parsed = render::parseStereoScenario(s.scenario.dump(), s.name + ".json", fs::temp_directory_path(), any);
    EXPECT_EQ(parsed.name, s.name);
    EXPECT_GT(parsed.frames, 60) << s.name;  // at least 2 s at 30 Hz
    EXPECT_DOUBLE_EQ(parsed.subject.height_m, double(s.scenario["subject"]["height_m"]));
  }
}

TEST(StereoSuite, NothingToDrawFromIsAnError) {
  SuiteOptions o;
  EXPECT_THROW(drawStereoSuite(o), std::invalid_argument);
}

}  // namespace
}  // namespace mmmsim::scenarios

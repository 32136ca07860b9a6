// Scenarios: the format (parse errors name the file and key), the comparison with expectations,
// and the bundled suite — every scenarios/data/*.json must give its expected verdict, through
// the library and through `mmmsim scenario run`.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>

#include "cli_runner.hpp"
#include "mmmsim/core/atomic_file.hpp"
#include "mmmsim/core/error.hpp"
#include "mmmsim/scenarios/runner.hpp"
#include "mmmsim/scenarios/scenario.hpp"

using namespace mmmsim;
using namespace mmmsim::scenarios;

namespace {
const std::filesystem::path kData = std::filesystem::path(MMMSIM_SOURCE_DIR) / "scenarios" / "data";

std::string errorOf(const std::string& json) {
  try {
    parseScenario(json, "s.json", mmmLayout());
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}
}  // namespace

TEST(ScenarioFormat, ParsesKeyframesInDegreesAndJointArrays) {
  const Scenario s = parseScenario(R"({"name": "x", "angle_unit": "deg", "rate_hz": 50,
      "keyframes": [{"t_ms": 0, "pose": {"RE": [90, 0]}}, {"t_ms": 1000, "pose": {"RSx_joint": 45, "RTtx_joint": 100}}],
      "check": {"clearance_mm": 3}, "expect": {"verdict": "fail", "codes": ["SELF_COLLISION"], "also_allowed": ["JUMP"],
      "collision_between": [["Hand_L", "Hand_R"]], "joints": ["Elbow"]}})",
                                   "s.json", mmmLayout());
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.robot, "armar3");
  EXPECT_DOUBLE_EQ(s.rate_hz, 50);
  ASSERT_EQ(s.keyframes.size(), 2u);
  EXPECT_NEAR(s.keyframes[0].values.at("REx_joint"), M_PI / 2, 1e-12);
  EXPECT_DOUBLE_EQ(s.keyframes[0].values.at("REz_joint"), 0);
  EXPECT_NEAR(s.keyframes[1].values.at("RSx_joint"), M_PI / 4, 1e-12);
  EXPECT_DOUBLE_EQ(s.keyframes[1].values.at("RTtx_joint"), 100);  // translations stay in mm
  EXPECT_DOUBLE_EQ(s.options.clearance_mm, 3);
  EXPECT_DOUBLE_EQ(s.options.jump_rad, 0.5);  // SPEC default untouched
  EXPECT_FALSE(s.expect.pass);
  ASSERT_EQ(s.expect.codes.size(), 1u);
  EXPECT_EQ(s.expect.codes[0], validate::ReasonCode::SelfCollision);
  EXPECT_EQ(s.expect.also_allowed[0], validate::ReasonCode::Jump);
  EXPECT_EQ(s.expect.collision_between[0].second, "Hand_R");
  const Motion m = scenarioMotion(s, mmmLayout());
  EXPECT_EQ(m.frameCount(), 51);
  EXPECT_NEAR(m.frames(50, mmmLayout()->componentIndex("RSx_joint")), M_PI / 4, 1e-12);
}

TEST(ScenarioFormat, ErrorsNameTheFileAndTheKey) {
  EXPECT_NE(errorOf("{").find("s.json: not valid JSON"), std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0}], "expect": {"verdict": "pass"}, "colour": 1})").find("unknown key 'colour'"), std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0, "pose": {"XX": 1}}], "expect": {"verdict": "pass"}})").find("keyframes[0].pose.XX"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0, "pose": {"RE": [1]}}], "expect": {"verdict": "pass"}})").find("needs an array of 2"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 5}, {"t_ms": 5}], "expect": {"verdict": "pass"}})").find("t_ms must increase"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0}], "expect": {"verdict": "fail", "codes": ["BOGUS"]}})").find("unknown reason code 'BOGUS'"),
            std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0}], "expect": {"verdict": "fail"}})").find("must list its reason codes"), std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0}], "expect": {"verdict": "maybe"}})").find("expect.verdict"), std::string::npos);
  EXPECT_NE(errorOf(R"({"keyframes": [{"t_ms": 0}]})").find("missing expect"), std::string::npos);
  EXPECT_NE(errorOf(R"({"expect": {"verdict": "pass"}})").find("either keyframes or motion_file"), std::string::npos);
}

TEST(ScenarioCompare, VerdictMissingAndUnexpectedCodes) {
  validate::CheckResult r;
  r.pass = false;
  r.count_per_code[static_cast<size_t>(validate::ReasonCode::Jump)] = 2;
  Expectation e;
  e.pass = false;
  e.codes = {validate::ReasonCode::VelocityLimit};
  const auto m = compareWithExpectation(e, r, {});
  ASSERT_EQ(m.size(), 2u);
  EXPECT_EQ(m[0], "missing VELOCITY_LIMIT");
  EXPECT_EQ(m[1], "unexpected JUMP (2)");
  e.also_allowed = {validate::ReasonCode::Jump};
  EXPECT_EQ(compareWithExpectation(e, r, {}).size(), 1u);
  Expectation p;  // expected pass
  EXPECT_EQ(compareWithExpectation(p, r, {})[0], "expected pass, got fail");
}

TEST(ScenarioSuite, EveryBundledScenarioGivesItsExpectedVerdict) {
  const auto files = scenarioFiles(kData);
  ASSERT_GE(files.size(), 8u);
  std::set<std::string> names;
  for (const auto& f : files) {
    const ScenarioOutcome o = runScenarioFile(f);
    names.insert(o.name);
    EXPECT_TRUE(o.matches()) << o.name << ": " << (o.mismatches.empty() ? "" : o.mismatches[0]) << "\n" << o.summary;
  }
  for (const char* n : {"wave", "reach_forward", "point", "bow", "clap", "touch_head", "scratch_back", "fast_punch"})
    EXPECT_TRUE(names.count(n)) << n;
}

TEST(ScenarioSuite, CliRunsTheSuiteAndFlagsAMismatch) {
  const test::CliResult ok = test::runCli("scenario run " + (kData / "*.json").string());
  EXPECT_EQ(ok.exit_code, 0) << ok.out << ok.err;
  EXPECT_NE(ok.out.find("8 of 8 scenarios as expected"), std::string::npos) << ok.out;
  // The same motion with the opposite expectation must be reported as a mismatch (exit 1).
  const std::filesystem::path wrong = std::filesystem::temp_directory_path() / "mmmsim_wrong_clap.json";
  std::string text = readWholeFile(kData / "clap.json");
  text.replace(text.find("\"verdict\": \"fail\""), 17, "\"verdict\": \"pass\"");
  text.replace(text.find("\"codes\""), 7, "\"also_allowed\"");
  writeFileAtomically(wrong, text);
  const test::CliResult bad = test::runCli("scenario run " + wrong.string());
  EXPECT_EQ(bad.exit_code, 1) << bad.out << bad.err;
  EXPECT_NE(bad.out.find("WRONG"), std::string::npos);
  EXPECT_NE(bad.out.find("expected pass, got fail"), std::string::npos);
  const test::CliResult broken = test::runCli("scenario run /nonexistent/x.json");
  EXPECT_EQ(broken.exit_code, 2);
  std::filesystem::remove(wrong);
}

// reportJson: the keys of docs/report_schema.md, units, names, NaN as null.
#include <gtest/gtest.h>

#include <limits>
#include <numbers>

#include "check_fixtures.hpp"
#include "mmmsim/validate/report.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

TEST(ReportJson, PassHasAllKeysAndZeroCounts) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(120));
  const CheckResult r = s.runAll();
  const auto j = reportJson(r, s.input(), {"swing", "gentle.txt", "", "0.1.0"});
  EXPECT_EQ(j["schema"], "mmmsim-check-report/1");
  EXPECT_EQ(j["verdict"], "pass");
  EXPECT_EQ(j["frames"], 120);
  EXPECT_EQ(j["checked_states"], 120);
  EXPECT_TRUE(j["violations"].is_array());
  EXPECT_TRUE(j["violations"].empty());
  ASSERT_EQ(j["summary"].size(), static_cast<size_t>(kReasonCodeCount));
  for (ReasonCode c : kAllReasonCodes) EXPECT_EQ(j["summary"][std::string(codeName(c))], 0);
  EXPECT_DOUBLE_EQ(j["duration_ms"].get<double>(), 1190.0);
  EXPECT_EQ(j["joints"].size(), 3u);
  EXPECT_EQ(j["joints"][2]["unit"], "mm");
  EXPECT_DOUBLE_EQ(j["joints"][2]["hi"].get<double>(), 500.0);
  EXPECT_TRUE(j["joints"][0]["velocity_limit"].is_null());  // unlimited
  EXPECT_FALSE(j.contains("converted_from"));
}

TEST(ReportJson, ViolationsCarryCodeFramesSubjectValueLimit) {
  Motion m = test::gentleSwing(100);
  m.frames(10, 1) = 2.2;
  for (int k = 60; k < 63; ++k) m.frames(k, 0) = std::numbers::pi / 2, m.frames(k, 1) = 0;
  m.frames(80, 2) = std::numeric_limits<double>::quiet_NaN();
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.options.jump_rad = 10;
  s.options.check_between_frames = false;
  const CheckResult r = s.runAll();
  const auto j = reportJson(r, s.input(), {"swing", "bad.txt", "mmm", ""});
  EXPECT_EQ(j["verdict"], "fail");
  EXPECT_EQ(j["converted_from"], "mmm");
  bool limit = false, collision = false, nonfinite = false;
  for (const auto& v : j["violations"]) {
    for (const char* key : {"code", "frame_first", "frame_last", "value", "limit", "unit"}) EXPECT_TRUE(v.contains(key)) << key;
    if (v["code"] == "JOINT_LIMIT") {
      limit = true;
      EXPECT_EQ(v["joint"], "elbow");
      EXPECT_EQ(v["frame_first"], 10);
      EXPECT_EQ(v["frame_last"], 10);
      EXPECT_DOUBLE_EQ(v["value"].get<double>(), 2.2);
      EXPECT_DOUBLE_EQ(v["limit"].get<double>(), 1.995);
      EXPECT_EQ(v["unit"], "rad");
      EXPECT_DOUBLE_EQ(v["time_first_ms"].get<double>(), 100.0);
    }
    if (v["code"] == "SELF_COLLISION" && v["geoms"][1] == "arm") {
      collision = true;
      EXPECT_EQ(v["geoms"][0], "post");
      EXPECT_EQ(v["bodies"][0], "torso");
      EXPECT_FALSE(v.contains("joint"));
      EXPECT_EQ(v["frame_first"], 60);
      EXPECT_EQ(v["frame_last"], 62);
      EXPECT_LT(v["value"].get<double>(), 0.0);
      EXPECT_EQ(v["between_frames"], false);
      EXPECT_EQ(v["unit"], "mm");
    }
    if (v["code"] == "NONFINITE") {
      nonfinite = true;
      EXPECT_TRUE(v["value"].is_null());
      EXPECT_EQ(v["joint"], "slide");
      EXPECT_EQ(v["detail"], "position");
    }
  }
  EXPECT_TRUE(limit && collision && nonfinite);
  EXPECT_EQ(j["summary"]["NONFINITE"], 1);
  EXPECT_GE(j["summary"]["SELF_COLLISION"].get<int>(), 1);
  EXPECT_TRUE(nlohmann::json::parse(j.dump()).is_object());
}

TEST(ReportSummary, VerdictCountsAndWorstOffenders) {
  Motion m = test::gentleSwing(100);
  m.frames(10, 1) = 2.2;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const std::string pass = formatSummary(CheckSetup(test::compileMjcf(test::kSwingMjcf), test::gentleSwing()).runAll(), s.input(),
                                         {"swing", "ok.txt", "", ""});
  EXPECT_EQ(pass.rfind("PASS: ok.txt on swing", 0), 0u) << pass;
  const std::string fail = formatSummary(s.runAll(), s.input(), {"swing", "bad.txt", "", ""});
  EXPECT_EQ(fail.rfind("FAIL: bad.txt on swing: 100 frames", 0), 0u) << fail;
  EXPECT_NE(fail.find("JOINT_LIMIT 1"), std::string::npos) << fail;
  EXPECT_NE(fail.find("JUMP 1"), std::string::npos) << fail;
  EXPECT_NE(fail.find("elbow"), std::string::npos) << fail;
  EXPECT_NE(fail.find("frame 10"), std::string::npos) << fail;
  EXPECT_NE(fail.find("vs limit 1.995 rad"), std::string::npos) << fail;
}

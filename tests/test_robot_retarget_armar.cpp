// Generic retargeting on ARMAR-III (models/robots/armar3.json: no floating base, no feet) scored
// against f2, the closed form, with `mmmsim score`'s measure (validate::scoreArmarMotion): the
// definition's alignment is the score's correspondence, and where f2's output passes `check`, the
// generic retargeting's mean segment errors are within 0.5° of f2's, segment by segment.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>

#include "cli_runner.hpp"
#include "mmmsim/converters/armar_correspondence.hpp"
#include "mmmsim/converters/f2_armar.hpp"
#include "mmmsim/converters/motion_io.hpp"
#include "mmmsim/converters/robot_retarget/robot_retarget.hpp"
#include "mmmsim/models/armar3_model.hpp"
#include "mmmsim/models/mmm_model.hpp"
#include "mmmsim/scenarios/scenario.hpp"
#include "mmmsim/validate/check_on_robot.hpp"
#include "mmmsim/validate/converter_score.hpp"
#include "mmmsim/validate/robot.hpp"

namespace mmmsim {
namespace {

using converters::RobotRetarget;

constexpr double kAcceptanceDeg = 0.5;  // issue 21: generic within 0.5° of f2 (per segment, mean)

struct Case {
  std::string name;
  Motion mmm;
  double height_m;
};

Case kitml() {
  const auto path = std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml";
  const converters::MotionRead r = converters::readMotionAnyDetailed(path, converters::MotionFormat::Kit);
  return {"kitml_00001", r.motion, r.height_m.value_or(1.75)};
}

Case scenario(const std::string& name) {
  const auto path = std::string(MMMSIM_SOURCE_DIR) + "/scenarios/data/" + name + ".json";
  const scenarios::Scenario s = scenarios::loadScenario(path, mmmLayout());
  return {name, scenarios::scenarioMotion(s, mmmLayout()), 1.75};
}

/// "PASS", or the violation codes with their counts ("FAIL: JOINT_LIMIT 1 SELF_COLLISION 22").
std::string codes(const validate::CheckResult& r) {
  if (r.pass) return "PASS";
  std::map<std::string, int> n;
  for (const validate::Violation& v : r.violations) ++n[std::string(validate::codeName(v.code))];
  std::string s = "FAIL:";
  for (const auto& [code, count] : n) s += " " + code + " " + std::to_string(count);
  return s;
}

RobotRetarget& armarRetarget(double height_m) {
  static std::map<double, std::unique_ptr<RobotRetarget>> cache;
  auto& r = cache[height_m];
  if (!r) {
    const auto robot = validate::armar3Robot();
    r = std::make_unique<RobotRetarget>(robot->model, robot->layout, *robot->definition, height_m, converters::retargetOptions(*robot->definition));
  }
  return *r;
}

models::ModelDescription mmmModel(double height_m) {
  models::MmmParams p;
  p.height_m = height_m;
  p.allowed_collisions = false;
  return models::buildMmm(p);
}

TEST(RobotRetargetArmar, TheDefinitionsAlignmentIsTheScoresCorrespondence) {
  // With the definition's retarget_reference (f2 of the MMM zero pose) every aligned segment frame
  // is converters/retarget's R_link_segment: the generic retargeting aims at what score measures.
  const auto robot = validate::armar3Robot();
  ASSERT_TRUE(robot->definition);
  EXPECT_FALSE(robot->ground);
  const converters::ArmarCorrespondence corr(*robot->description);
  RobotRetarget& rt = armarRetarget(1.75);
  int matched = 0;
  for (const converters::AlignedSegment& a : rt.segments()) {
    const std::string body = mj_id2name(robot->model.get(), mjOBJ_BODY, a.robot_body);
    for (const converters::SegmentCorrespondence& s : corr.segments()) {
      if (s.mmm_body != a.mmm_body || s.armar_body != body) continue;
      ++matched;
      EXPECT_LT((a.C * s.R_link_segment - Eigen::Matrix3d::Identity()).norm(), 1e-9) << a.name;
    }
  }
  EXPECT_EQ(matched, static_cast<int>(corr.segments().size()));  // every score segment is in the definition
  EXPECT_EQ(matched, static_cast<int>(rt.segments().size()));
}

TEST(RobotRetargetArmar, OutputIsAnArmarMotionWithinItsRanges) {
  const Case c = scenario("wave");
  const Motion out = armarRetarget(c.height_m).retarget(c.mmm);
  EXPECT_EQ(out.layout->name(), models::armar3Layout()->name());
  ASSERT_EQ(out.frameCount(), c.mmm.frameCount());
  const models::ModelDescription& d = *validate::armar3Robot()->description;
  for (int i = 0; i < out.dof(); ++i) {
    const models::JointDesc& j = d.joint(i);
    if (!j.limited) continue;
    EXPECT_GE(out.frames.col(i).minCoeff(), j.range_lo) << j.name;
    EXPECT_LE(out.frames.col(i).maxCoeff(), j.range_hi) << j.name;
  }
}

TEST(RobotRetargetArmar, SegmentErrorsWithinHalfADegreeOfF2WhereF2IsFeasible) {
  const auto robot = validate::armar3Robot();
  const converters::MmmToArmar f2(*robot->description);
  std::vector<Case> cases{kitml()};
  for (const char* s : {"wave", "reach_forward", "point", "bow", "clap", "fast_punch", "scratch_back", "touch_head"}) cases.push_back(scenario(s));
  int feasible = 0;
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    const models::ModelDescription human = mmmModel(c.height_m);
    const Motion by_f2 = f2.convert(c.mmm);
    converters::RobotRetargetReport rep;
    const Motion generic = armarRetarget(c.height_m).retarget(c.mmm, &rep);
    const validate::ConverterScore s_f2 = validate::scoreArmarMotion(c.mmm, by_f2, human, *robot->description);
    const validate::ConverterScore s_gen = validate::scoreArmarMotion(c.mmm, generic, human, *robot->description);
    const validate::ConverterScore s_clamped = validate::scoreMmmToArmar(c.mmm, human, *robot->description, {true});
    const validate::CheckResult check_f2 = validate::checkOnRobot(robot, by_f2).result;
    const validate::CheckResult check_gen = validate::checkOnRobot(robot, generic).result;
    const bool f2_passes = check_f2.pass;
    feasible += f2_passes;
    std::printf("%s: %d frames, %.0f frames/s, %.1f iterations/frame; check f2 %s, generic %s\n", c.name.c_str(), rep.frames,
                rep.frames / rep.seconds, double(rep.iterations) / rep.frames, codes(check_f2).c_str(), codes(check_gen).c_str());
    ASSERT_EQ(s_f2.segments.size(), s_gen.segments.size());
    for (size_t k = 0; k < s_f2.segments.size(); ++k) {
      const validate::Summary& a = s_f2.segments[k].summary;
      const validate::Summary& b = s_gen.segments[k].summary;
      const validate::Summary& cl = s_clamped.segments[k].summary;
      std::printf("  %-11s mean f2 %6.2f° generic %6.2f° (%+.2f) f2 clamped %6.2f°   median f2 %6.2f° generic %6.2f° f2 clamped %6.2f°\n",
                  s_f2.segments[k].segment.c_str(), a.mean, b.mean, b.mean - a.mean, cl.mean, a.median, b.median, cl.median);
      if (f2_passes) {
        EXPECT_LE(b.mean - a.mean, kAcceptanceDeg) << s_f2.segments[k].segment;
      }
    }
  }
  EXPECT_GT(feasible, 0);  // the acceptance was tested on something
}

TEST(RobotRetargetArmar, ConvertToTheDefinitionIsGenericToArmar3StaysF2) {
  test::TempDir dir("mmmsim_armar_generic");
  const std::string in = std::string(MMMSIM_SHARED_DIR) + "/data/external/mmm/kitml_00001_mmm.xml";
  const std::string def = std::string(MMMSIM_SOURCE_DIR) + "/models/robots/armar3.json";
  const test::CliResult generic = test::runCli("convert --from kit --to " + def + " " + in + " " + (dir / "generic.txt"));
  ASSERT_EQ(generic.exit_code, 0) << generic.err;
  EXPECT_NE(generic.out.find("generic retargeting"), std::string::npos) << generic.out;
  const test::CliResult f2 = test::runCli("convert --from kit --to armar3 " + in + " " + (dir / "f2.txt"));
  ASSERT_EQ(f2.exit_code, 0) << f2.err;
  EXPECT_NE(f2.out.find("(f2)"), std::string::npos) << f2.out;
  // The generic output is an ARMAR-III trajectory `check --robot armar3` reads (27 joints + time).
  const test::CliResult check = test::runCli("check --robot armar3 " + (dir / "generic.txt"));
  EXPECT_NE(check.out.find("on armar3: 378 frames"), std::string::npos) << check.out << check.err;
  const test::CliResult with_mjcf = test::runCli("convert --from kit --to " + def + " --robot-mjcf x.xml " + in + " " + (dir / "x.txt"));
  EXPECT_NE(with_mjcf.err.find("--robot-mjcf does not apply"), std::string::npos) << with_mjcf.err;
}

}  // namespace
}  // namespace mmmsim

// TimestampCheck: decreasing, repeated, irregular steps.
#include <gtest/gtest.h>

#include "check_fixtures.hpp"
#include "mmmsim/validate/timestamp_check.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

namespace {
CheckResult runWith(const std::function<void(std::vector<double>&)>& edit) {
  Motion m = test::gentleSwing(50);
  edit(m.timestamps_ms);
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  return s.runOne<TimestampCheck>();
}
}  // namespace

TEST(TimestampCheck, RegularPasses) { EXPECT_TRUE(runWith([](std::vector<double>&) {}).pass); }

TEST(TimestampCheck, Decreasing) {
  const CheckResult r = runWith([](std::vector<double>& t) { t[10] = t[8]; });
  // step 9→10 negative (−10 ms), step 10→11 is 30 ms: irregular.
  ASSERT_EQ(r.violations.size(), 2u);
  EXPECT_STREQ(r.violations[0].detail, "decreasing");
  EXPECT_EQ(r.violations[0].frame_first, 9);
  EXPECT_EQ(r.violations[0].frame_last, 10);
  EXPECT_NEAR(r.violations[0].value, -10, 1e-9);
  EXPECT_NEAR(r.violations[0].limit, 10, 1e-9);
  EXPECT_STREQ(r.violations[1].detail, "irregular");
  EXPECT_EQ(r.violations[1].frame_first, 10);
}

TEST(TimestampCheck, Repeated) {
  const CheckResult r = runWith([](std::vector<double>& t) {
    for (size_t k = 20; k < t.size(); ++k) t[k] -= 10;
  });
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_STREQ(r.violations[0].detail, "repeated");
  EXPECT_EQ(r.violations[0].frame_first, 19);
  EXPECT_EQ(r.violations[0].frame_last, 20);
}

TEST(TimestampCheck, IrregularBeyondTolerance) {
  // A 10.5 ms step among 10 ms steps: 5 % off.
  auto shift = [](std::vector<double>& t) {
    for (size_t k = 30; k < t.size(); ++k) t[k] += 0.5;
  };
  const CheckResult r = runWith(shift);
  ASSERT_EQ(r.violations.size(), 1u);
  EXPECT_STREQ(r.violations[0].detail, "irregular");
  EXPECT_EQ(r.violations[0].frame_first, 29);
  EXPECT_NEAR(r.violations[0].value, 10.5, 1e-9);
  Motion m = test::gentleSwing(50);
  shift(m.timestamps_ms);
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  s.options.timestamp_tolerance = 0.1;
  EXPECT_TRUE(s.runOne<TimestampCheck>().pass);
}

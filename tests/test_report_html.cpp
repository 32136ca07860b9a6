// formatReportHtml: self-contained page with one SVG per joint, velocity plot, collision
// timeline and an optional embedded PNG.
#include <gtest/gtest.h>

#include <numbers>

#include "check_fixtures.hpp"
#include "mmmsim/validate/report.hpp"

using namespace mmmsim;
using namespace mmmsim::validate;
using mmmsim::test::CheckSetup;

namespace {
size_t countOf(const std::string& s, const std::string& what) {
  size_t n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}
}  // namespace

TEST(ReportHtml, SelfContainedWithAllPlots) {
  Motion m = test::gentleSwing(3000);
  for (int k = 100; k < 110; ++k) m.frames(k, 0) = std::numbers::pi / 2, m.frames(k, 1) = 0;
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  for (JointLimit& l : s.limits.joint) l.velocity = 1;
  const CheckResult r = s.runAll();
  const std::string html = formatReportHtml(r, s.input(), {"swing", "m<1>.txt", "", ""});
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("FAIL"), std::string::npos);
  EXPECT_NE(html.find("m&lt;1&gt;.txt"), std::string::npos) << "names are escaped";
  // One SVG per joint + velocity + timeline.
  EXPECT_EQ(countOf(html, "<svg "), 3u + 2u);
  for (const char* j : {"yaw [rad]", "elbow [rad]", "slide [mm]"}) EXPECT_NE(html.find(j), std::string::npos) << j;
  EXPECT_NE(html.find("post / arm"), std::string::npos);
  EXPECT_NE(html.find("No picture of the worst frame"), std::string::npos);
  // Nothing fetched from elsewhere: only the SVG namespace URL.
  EXPECT_EQ(countOf(html, "http://") + countOf(html, "https://"), countOf(html, "http://www.w3.org/2000/svg"));
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);
  // 3000 frames on a 824 px wide plot: thinned to at most 4 points per pixel column.
  // (A plain search: libstdc++'s recursive std::regex overflows the stack on such long attributes.)
  size_t longest = 0;
  const std::string key = "points=\"";
  for (size_t at = html.find(key); at != std::string::npos; at = html.find(key, at)) {
    at += key.size();
    const size_t end = html.find('"', at);
    ASSERT_NE(end, std::string::npos);
    longest = std::max(longest, static_cast<size_t>(std::count(html.begin() + static_cast<long>(at), html.begin() + static_cast<long>(end), ' ')));
  }
  EXPECT_GT(longest, 100u);
  EXPECT_LT(longest, 4u * 830u);
}

TEST(ReportHtml, EmbedsThePngAsBase64) {
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), test::gentleSwing(50));
  const std::string png = std::string("\x89PNG\r\n\x1a\n", 8) + "abc";
  const std::string html = formatReportHtml(s.runAll(), s.input(), {"swing", "x", "", ""}, png, "frame 3");
  // base64 of the 11 bytes above.
  EXPECT_NE(html.find("src=\"data:image/png;base64,iVBORw0KGgphYmM=\""), std::string::npos);
  EXPECT_NE(html.find("frame 3"), std::string::npos);
  EXPECT_NE(html.find("PASS"), std::string::npos);
  EXPECT_NE(html.find("No violations."), std::string::npos);
}

TEST(ReportHtml, FindingsAreGroupedByCodeAndSubjectWithMergedRanges) {
  // Three separate excursions of the yaw joint beyond its range and one of the elbow: two groups,
  // the yaw group listing its three merged ranges, and the long one-row-per-violation table
  // collapsed after the plots.
  Motion m = test::gentleSwing(600);
  for (int first : {100, 120, 300})
    for (int k = first; k < first + 10; ++k) m.frames(k, 0) = 3.5;  // range ±3
  for (int k = 400; k < 405; ++k) m.frames(k, 1) = 2.5;              // range ±2
  CheckSetup s(test::compileMjcf(test::kSwingMjcf), m);
  const CheckResult r = s.runAll();
  const std::string html = formatReportHtml(r, s.input(), {"swing", "m.txt", "", ""});
  const size_t grouped = html.find("Findings by code and subject"), details = html.find("<details>");
  ASSERT_NE(grouped, std::string::npos);
  ASSERT_NE(details, std::string::npos);
  EXPECT_LT(grouped, html.find("<svg ")) << "the grouped findings come first";
  EXPECT_GT(details, html.rfind("</svg>")) << "the long table is collapsed after the plots";
  EXPECT_NE(html.find("<td>yaw</td><td>3</td><td>100–109, 120–129, 300–309</td>"), std::string::npos) << html.substr(grouped, 2000);
  EXPECT_NE(html.find("<td>elbow</td><td>1</td><td>400–404</td>"), std::string::npos);
}

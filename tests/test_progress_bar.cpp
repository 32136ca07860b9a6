// The one progress bar: live redraws, lines per N % off a terminal, the final line, disabled.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>

#include "mmmsim/core/progress_bar.hpp"

using mmmsim::ProgressBar;

namespace {

std::string run(ProgressBar::Mode mode, int line_every_percent, long total) {
  std::FILE* f = std::tmpfile();
  {
    ProgressBar bar("job", total, mode, f, line_every_percent);
    for (long i = 1; i <= total; ++i) bar.update(i);
    bar.finish();
  }
  std::rewind(f);
  std::string out;
  for (int c; (c = std::fgetc(f)) != EOF;) out += static_cast<char>(c);
  std::fclose(f);
  return out;
}

int count(const std::string& s, const std::string& what) {
  int n = 0;
  for (size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + 1)) ++n;
  return n;
}

}  // namespace

TEST(ProgressBar, LiveBarEndsFullAndPrintsTheFinalLine) {
  const std::string out = run(ProgressBar::Mode::Always, 0, 50);
  EXPECT_NE(out.find("\rjob [##############################] 50/50"), std::string::npos);
  EXPECT_NE(out.find("job: 50 frames in "), std::string::npos);
}

TEST(ProgressBar, OffATerminalOneLinePerStepOrOnlyTheFinalLine) {
  // tmpfile() is not a terminal: Auto is not live.
  const std::string lines = run(ProgressBar::Mode::Auto, 10, 200);
  EXPECT_EQ(count(lines, "\r"), 0);
  EXPECT_EQ(count(lines, "%"), 11);  // 0 %, 10 %, …, 100 %
  EXPECT_NE(lines.find("job: 100% (200/200)\n"), std::string::npos);
  const std::string quiet = run(ProgressBar::Mode::Auto, 0, 200);
  EXPECT_EQ(count(quiet, "\n"), 1);
  EXPECT_EQ(run(ProgressBar::Mode::Never, 10, 200), "");
}

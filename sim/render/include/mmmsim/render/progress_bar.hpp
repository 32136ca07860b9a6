#pragma once
// A one-line progress bar on stderr for long loops: "label [#####.....] 12/60  8.3 frames/s".
// Redrawn at most 10 times a second, and only when stderr is a terminal (or when forced);
// finish() prints the final line either way unless the bar is disabled.
#include <chrono>
#include <cstdio>
#include <string>

namespace mmmsim::render {

class ProgressBar {
 public:
  enum class Mode { Auto, Always, Never };
  ProgressBar(std::string label, int total, Mode mode = Mode::Auto, std::FILE* stream = stderr);
  /// `done` items are complete.
  void update(int done);
  /// Prints the final line ("label: 60 frames in 7.2 s (8.3 frames/s)").
  void finish();

 private:
  void draw(int done);
  std::string label_;
  int total_;
  bool live_;
  bool enabled_;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  int done_ = 0;
};

}  // namespace mmmsim::render

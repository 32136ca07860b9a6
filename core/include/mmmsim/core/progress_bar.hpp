#pragma once
// A one-line progress bar on stderr for long loops: "label [#####.....] 12/60  8.3 frames/s",
// the one progress display of the project (render, fit, ...). On a terminal (or when forced) the
// bar is redrawn in place at most 10 times a second, with the estimated time left; elsewhere (logs, pipes) it prints one line
// per `line_every_percent` % if that is > 0, else nothing until finish(). finish() prints the
// final line either way unless the bar is disabled.
#include <chrono>
#include <cstdio>
#include <string>

namespace mmmsim {

class ProgressBar {
 public:
  enum class Mode { Auto, Always, Never };
  /// `total` items (frames) to do; Auto draws the live bar only when `stream` is a terminal.
  ProgressBar(std::string label, long total, Mode mode = Mode::Auto, std::FILE* stream = stderr, int line_every_percent = 0);
  /// `done` items are complete.
  void update(long done);
  /// Prints the final line ("label: 60 frames in 7.2 s (8.3 frames/s)").
  void finish();
  /// What is counted ("frames" unless set; batch counts "items").
  void setUnit(std::string unit) { unit_ = std::move(unit); }

 private:
  void draw(long done);
  std::string label_;
  std::string unit_ = "frames";
  long total_;
  bool live_;
  bool enabled_;
  int line_every_percent_;
  int last_line_step_ = -1;
  std::FILE* stream_;
  std::chrono::steady_clock::time_point start_, last_draw_;
  long done_ = 0;
};

}  // namespace mmmsim

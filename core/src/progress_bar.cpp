// Progress bar on stderr (see progress_bar.hpp).
#include "mmmsim/core/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>

namespace mmmsim {

ProgressBar::ProgressBar(std::string label, long total, Mode mode, std::FILE* stream, int line_every_percent)
    : label_(std::move(label)), total_(std::max(total, 1L)), line_every_percent_(std::max(line_every_percent, 0)), stream_(stream) {
  enabled_ = mode != Mode::Never;
  live_ = mode == Mode::Always || (mode == Mode::Auto && isatty(fileno(stream)));
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_ - std::chrono::seconds(1);
}

void ProgressBar::update(long done) {
  done_ = done;
  if (!enabled_) return;
  if (!live_) {
    if (line_every_percent_ == 0) return;
    const int step = static_cast<int>(100 * std::clamp(done, 0L, total_) / total_) / line_every_percent_;
    if (step == last_line_step_) return;
    last_line_step_ = step;
    std::fprintf(stream_, "%s: %d%% (%ld/%ld)\n", label_.c_str(), step * line_every_percent_, done, total_);
    std::fflush(stream_);
    return;
  }
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done);
}

void ProgressBar::draw(long done) {
  constexpr long kWidth = 30;
  const long filled = kWidth * std::clamp(done, 0L, total_) / total_;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0.0;
  std::string eta;
  if (rate > 0 && done < total_) {
    const long left_s = std::lround(static_cast<double>(total_ - done) / rate);
    eta = left_s >= 60 ? "  ETA " + std::to_string(left_s / 60) + "m" + std::to_string(left_s % 60) + "s" : "  ETA " + std::to_string(left_s) + "s";
  }
  std::fprintf(stream_, "\r%s [%s] %ld/%ld  %.1f %s/s%s   ", label_.c_str(), bar.c_str(), done, total_, rate, unit_.c_str(), eta.c_str());
  std::fflush(stream_);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (live_) std::fputc('\n', stream_);
  std::fprintf(stream_, "%s: %ld %s in %.1f s (%.1f %s/s)\n", label_.c_str(), done_, unit_.c_str(), seconds,
               seconds > 0 ? static_cast<double>(done_) / seconds : 0.0, unit_.c_str());
  std::fflush(stream_);
}

}  // namespace mmmsim

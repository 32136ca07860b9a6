// Progress bar on stderr (see progress_bar.hpp).
#include "mmmsim/render/progress_bar.hpp"

#include <unistd.h>

#include <algorithm>

namespace mmmsim::render {

ProgressBar::ProgressBar(std::string label, int total, Mode mode, std::FILE* stream)
    : label_(std::move(label)), total_(std::max(total, 1)), stream_(stream) {
  enabled_ = mode != Mode::Never;
  live_ = mode == Mode::Always || (mode == Mode::Auto && isatty(fileno(stream)));
  start_ = std::chrono::steady_clock::now();
  last_draw_ = start_ - std::chrono::seconds(1);
}

void ProgressBar::update(int done) {
  done_ = done;
  if (!enabled_ || !live_) return;
  const auto now = std::chrono::steady_clock::now();
  if (done < total_ && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw(done);
}

void ProgressBar::draw(int done) {
  constexpr int kWidth = 30;
  const int filled = static_cast<int>(static_cast<long long>(kWidth) * std::clamp(done, 0, total_) / total_);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  std::string bar(static_cast<size_t>(filled), '#');
  bar.append(static_cast<size_t>(kWidth - filled), '.');
  std::fprintf(stream_, "\r%s [%s] %d/%d  %.1f frames/s", label_.c_str(), bar.c_str(), done, total_,
               seconds > 0 ? done / seconds : 0.0);
  std::fflush(stream_);
}

void ProgressBar::finish() {
  if (!enabled_) return;
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  if (live_) std::fputc('\n', stream_);
  std::fprintf(stream_, "%s: %d frames in %.1f s (%.1f frames/s)\n", label_.c_str(), done_, seconds,
               seconds > 0 ? done_ / seconds : 0.0);
  std::fflush(stream_);
}

}  // namespace mmmsim::render

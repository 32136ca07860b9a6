// Background PNG encoding and writing (see async_png_writer.hpp).
#include "mmmsim/render/async_png_writer.hpp"

#include <opencv2/imgcodecs.hpp>
#include <stdexcept>

#include "mmmsim/core/atomic_file.hpp"

namespace mmmsim::render {

void encodePng(const cv::Mat& image, std::vector<unsigned char>& out) {
  if (!cv::imencode(".png", image, out, {cv::IMWRITE_PNG_COMPRESSION, 1, cv::IMWRITE_PNG_STRATEGY, cv::IMWRITE_PNG_STRATEGY_HUFFMAN_ONLY}))
    throw std::runtime_error("cannot encode a PNG image");
}

AsyncPngWriter::AsyncPngWriter(int slots) : slots_(static_cast<size_t>(std::max(slots, 1))), ring_(slots_.size()) {
  for (int i = static_cast<int>(slots_.size()) - 1; i >= 0; --i) free_.push_back(i);
  thread_ = std::thread([this] { run(); });
}

AsyncPngWriter::~AsyncPngWriter() {
  {
    std::unique_lock lock(mutex_);
    done_.wait(lock, [this] { return queued_ == 0 && busy_ < 0; });
    stop_ = true;
  }
  work_.notify_all();
  thread_.join();
}

void AsyncPngWriter::rethrow() {
  if (error_) {
    std::exception_ptr e = error_;
    error_ = nullptr;
    std::rethrow_exception(e);
  }
}

void AsyncPngWriter::write(const std::filesystem::path& path, const cv::Mat& image) {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return !free_.empty() || error_; });
  rethrow();
  const int s = free_.back();
  free_.pop_back();
  lock.unlock();
  Slot& slot = slots_[static_cast<size_t>(s)];  // owned by this thread until queued
  image.copyTo(slot.image);
  slot.path = path;
  lock.lock();
  ring_[static_cast<size_t>((head_ + queued_) % static_cast<int>(ring_.size()))] = s;
  ++queued_;
  lock.unlock();
  work_.notify_one();
}

void AsyncPngWriter::flush() {
  std::unique_lock lock(mutex_);
  done_.wait(lock, [this] { return queued_ == 0 && busy_ < 0; });
  rethrow();
}

void AsyncPngWriter::run() {
  for (;;) {
    std::unique_lock lock(mutex_);
    work_.wait(lock, [this] { return stop_ || queued_ > 0; });
    if (queued_ == 0) return;  // stop_ with nothing left
    busy_ = ring_[static_cast<size_t>(head_)];
    head_ = (head_ + 1) % static_cast<int>(ring_.size());
    --queued_;
    lock.unlock();
    Slot& slot = slots_[static_cast<size_t>(busy_)];
    try {
      encodePng(slot.image, slot.encoded);
      writeFileAtomically(slot.path, [&slot](std::ostream& os) {
        os.write(reinterpret_cast<const char*>(slot.encoded.data()), static_cast<std::streamsize>(slot.encoded.size()));
      });
    } catch (...) {
      lock.lock();
      if (!error_) error_ = std::current_exception();
      lock.unlock();
    }
    lock.lock();
    free_.push_back(busy_);
    busy_ = -1;
    lock.unlock();
    done_.notify_all();
  }
}

}  // namespace mmmsim::render

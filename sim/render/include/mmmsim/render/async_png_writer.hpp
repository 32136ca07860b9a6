#pragma once
// Encodes and writes PNG files on one background thread, so that PNG compression (tens of ms
// per 640×480 image with libpng) overlaps with rendering. Images are copied into a fixed ring of
// slots (no allocation per image once the slots have their size); write() blocks while every
// slot is busy. Each file is written atomically (writeFileAtomically).
#include <condition_variable>
#include <exception>
#include <filesystem>
#include <mutex>
#include <opencv2/core.hpp>
#include <thread>
#include <vector>

namespace mmmsim::render {

class AsyncPngWriter {
 public:
  explicit AsyncPngWriter(int slots = 4);
  ~AsyncPngWriter();  ///< waits for the queued files (errors are dropped: call flush() first)
  AsyncPngWriter(const AsyncPngWriter&) = delete;
  AsyncPngWriter& operator=(const AsyncPngWriter&) = delete;

  /// Queues `image` (8- or 16-bit, 1 or 3 channels; copied) for `path`. Rethrows an earlier
  /// write error.
  void write(const std::filesystem::path& path, const cv::Mat& image);
  /// Waits until every queued file is written; rethrows the first error.
  void flush();

 private:
  struct Slot {
    cv::Mat image;
    std::filesystem::path path;
    std::vector<unsigned char> encoded;
  };
  void run();
  void rethrow();

  std::vector<Slot> slots_;
  std::vector<int> ring_;  // queued slot indices, FIFO in [head_, head_ + queued_)
  int head_ = 0, queued_ = 0, busy_ = -1;
  std::vector<int> free_;
  bool stop_ = false;
  std::exception_ptr error_;
  std::mutex mutex_;
  std::condition_variable work_, done_;
  std::thread thread_;
};

/// Encodes one image as PNG with the settings the sequence writer uses (zlib level 1,
/// Huffman-only: the fastest of OpenCV's options for rendered and noisy images alike).
void encodePng(const cv::Mat& image, std::vector<unsigned char>& out);

}  // namespace mmmsim::render

#pragma once
// A small persistent pool for the particle loops: parallelFor(n, f) runs f(i) for i in [0, n) on
// the calling thread plus (threads − 1) workers, each taking one contiguous block, and returns
// when all are done. Workers sleep on a condition variable between calls (no busy waiting, which
// matters on a shared 2-core machine). Results do not depend on the thread count as long as f(i)
// only writes to slot i.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace mmmsim::tracker {

class ThreadPool {
 public:
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// f(i) for every i in [0, n); blocks until every block is done. When f throws, its block stops
  /// at that index, the other blocks run on, and once all have finished the exception of the
  /// lowest block that threw is rethrown here (the others are dropped); the pool stays usable.
  void parallelFor(int n, const std::function<void(int)>& f);

 private:
  void work(int worker);
  void runBlock(int block, int blocks);

  std::vector<std::thread> workers_;
  std::vector<std::exception_ptr> errors_;  ///< per block, written by its thread only
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int)>* job_ = nullptr;
  int n_ = 0;
  long generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
};

}  // namespace mmmsim::tracker

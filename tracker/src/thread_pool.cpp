#include "mmmsim/tracker/thread_pool.hpp"

#include <algorithm>

namespace mmmsim::tracker {

ThreadPool::ThreadPool(int threads) : errors_(static_cast<size_t>(std::max(1, threads))) {
  for (int w = 1; w < std::max(1, threads); ++w) workers_.emplace_back([this, w] { work(w); });
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void ThreadPool::runBlock(int block, int blocks) {
  const int begin = static_cast<int>(static_cast<long>(n_) * block / blocks);
  const int end = static_cast<int>(static_cast<long>(n_) * (block + 1) / blocks);
  try {
    for (int i = begin; i < end; ++i) (*job_)(i);
  } catch (...) {
    errors_[static_cast<size_t>(block)] = std::current_exception();
  }
}

void ThreadPool::parallelFor(int n, const std::function<void(int)>& f) {
  if (workers_.empty() || n < 2) {
    for (int i = 0; i < n; ++i) f(i);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    job_ = &f;
    n_ = n;
    pending_ = static_cast<int>(workers_.size());
    for (std::exception_ptr& e : errors_) e = nullptr;
    ++generation_;
  }
  start_.notify_all();
  runBlock(0, threads());  // catches: the workers use f until pending_ drops to 0
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [this] { return pending_ == 0; });
  job_ = nullptr;
  for (const std::exception_ptr& e : errors_)
    if (e) std::rethrow_exception(e);
}

void ThreadPool::work(int worker) {
  long seen = 0;
  for (;;) {
    std::unique_lock<std::mutex> lock(mutex_);
    start_.wait(lock, [&] { return stop_ || generation_ != seen; });
    if (stop_) return;
    seen = generation_;
    lock.unlock();
    runBlock(worker, threads());
    lock.lock();
    if (--pending_ == 0) done_.notify_one();
  }
}

}  // namespace mmmsim::tracker

// The particle loops' thread pool: every index runs exactly once for any thread count, and an
// exception thrown by the job (on the calling thread's share or on a worker's) reaches the caller
// only after every block has finished, leaving the pool usable.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>
#include <stdexcept>
#include <thread>
#include <vector>

#include "mmmsim/tracker/thread_pool.hpp"

using mmmsim::tracker::ThreadPool;

TEST(TrackerThreadPool, RunsEveryIndexOnceForAnyThreadCount) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 20; ++trial) {
    const int threads = 1 + static_cast<int>(rng() % 4);
    const int n = static_cast<int>(rng() % 200);
    ThreadPool pool(threads);
    std::vector<int> hits(static_cast<size_t>(n), 0);
    pool.parallelFor(n, [&](int i) { ++hits[static_cast<size_t>(i)]; });
    for (int i = 0; i < n; ++i) ASSERT_EQ(hits[static_cast<size_t>(i)], 1) << "threads " << threads << " n " << n << " i " << i;
  }
}

// The calling thread's block (the first) throws at once while the worker's block is still busy:
// parallelFor must wait for the worker before the exception leaves it (the job lives in the
// caller's frame), then rethrow it.
TEST(TrackerThreadPool, ExceptionOnTheCallingThreadsShareWaitsForTheWorkers) {
  ThreadPool pool(2);
  const int n = 200;
  std::atomic<int> worker_done{0};
  for (int round = 0; round < 3; ++round) {
    worker_done = 0;
    try {
      pool.parallelFor(n, [&](int i) {
        if (i == 0) throw std::runtime_error("calling thread's share");
        if (i >= n / 2) {
          if (i == n / 2) std::this_thread::sleep_for(std::chrono::milliseconds(30));
          ++worker_done;
        }
      });
      FAIL() << "no exception";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "calling thread's share");
      EXPECT_EQ(worker_done.load(), n / 2) << "returned before the worker's block finished";
    }
  }
  // Still usable.
  std::vector<int> hits(static_cast<size_t>(n), 0);
  pool.parallelFor(n, [&](int i) { hits[static_cast<size_t>(i)] = i; });
  for (int i = 0; i < n; ++i) EXPECT_EQ(hits[static_cast<size_t>(i)], i);
}

// A worker's block throws: no std::terminate, the exception reaches the caller; with both blocks
// throwing, the first block's exception is the one rethrown (independent of timing).
TEST(TrackerThreadPool, ExceptionOnAWorkerReachesTheCaller) {
  ThreadPool pool(3);
  const int n = 90;
  for (int round = 0; round < 5; ++round) {
    std::atomic<int> ran{0};
    try {
      pool.parallelFor(n, [&](int i) {
        ++ran;
        if (i == n - 1) throw std::out_of_range("last worker's share");
      });
      FAIL() << "no exception";
    } catch (const std::out_of_range& e) {
      EXPECT_STREQ(e.what(), "last worker's share");
      EXPECT_EQ(ran.load(), n);
    }
    try {
      pool.parallelFor(n, [&](int i) {
        if (i == n - 1) throw std::out_of_range("worker");
        if (i == 0) {
          std::this_thread::sleep_for(std::chrono::milliseconds(5));
          throw std::invalid_argument("first block");
        }
      });
      FAIL() << "no exception";
    } catch (const std::invalid_argument& e) {
      EXPECT_STREQ(e.what(), "first block");
    }
  }
}

#pragma once
// The one way scc spreads independent jobs over cores (the workspace's file loading, scc
// generate's groups): parallelFor(count, threads, task) runs task(i, worker) for every i in
// [0, count) on up to `threads` threads, the calling one being worker 0, so that a job can use
// per-worker state (a diagnostics engine, a copy of the templates) without locks. Tasks are
// handed out in index order. If tasks throw, no further task is started and the exception of
// the lowest task index is rethrown once every thread stopped.
#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <system_error>
#include <thread>
#include <vector>

namespace scc {

// The cores to use when the user did not say: hardware_concurrency(), at least 1 and at most
// `cap` (more threads than files or groups only cost).
inline unsigned defaultThreads(unsigned cap = 64) {
  return std::clamp(std::thread::hardware_concurrency(), 1U, std::max(cap, 1U));
}

template <typename Task>
void parallelFor(std::size_t count, unsigned threads, const Task& task) {
  if (count == 0) return;
  threads = static_cast<unsigned>(std::min<std::size_t>(std::max(threads, 1U), count));
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex errorMutex;
  std::exception_ptr error;
  std::size_t errorTask = count;
  auto work = [&](unsigned worker) {
    while (!failed.load(std::memory_order_relaxed)) {
      std::size_t i = next.fetch_add(1, std::memory_order_relaxed);
      if (i >= count) break;
      try {
        task(i, worker);
      } catch (...) {
        std::lock_guard lock(errorMutex);
        if (i < errorTask) {
          errorTask = i;
          error = std::current_exception();
        }
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned w = 1; w < threads; ++w) {
    try {
      pool.emplace_back(work, w);
    } catch (const std::system_error&) {
      break;  // no more threads to be had: the ones there are do the work
    }
  }
  work(0);
  for (std::thread& t : pool)
    t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace scc

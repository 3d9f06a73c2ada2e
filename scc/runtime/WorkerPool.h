#pragma once
// The threads that execute run() (paper 3.3.4: run is the phase for long computations). The
// pool grows when every thread is busy (a run() that ignores isRunningTaskStopped() must not
// starve the others) and idle threads beyond the minimum exit after a while.
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace scc::runtime {

class WorkerPool {
 public:
  explicit WorkerPool(std::size_t minThreads = 2, std::size_t maxThreads = 256);
  ~WorkerPool();  // waits for running tasks to return
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void submit(std::function<void()> task);
  // Blocks until no task is queued or running, at most `timeout`; true if idle.
  bool waitIdle(std::chrono::milliseconds timeout);
  [[nodiscard]] std::size_t threadCount() const;

 private:
  void worker();

  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable idle_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  std::size_t minThreads_;
  std::size_t maxThreads_;
  std::size_t busy_ = 0;
  std::size_t alive_ = 0;
  bool stopping_ = false;
};

}  // namespace scc::runtime

#include "scc/runtime/WorkerPool.h"

#include <chrono>

namespace scc::runtime {

WorkerPool::WorkerPool(std::size_t minThreads, std::size_t maxThreads)
    : minThreads_(minThreads), maxThreads_(maxThreads) {}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : threads_) {
    if (t.joinable()) t.join();
  }
}

void WorkerPool::submit(std::function<void()> task) {
  std::lock_guard lock(mutex_);
  tasks_.push_back(std::move(task));
  // A new thread when every living thread is busy with a task already.
  if (busy_ + tasks_.size() > alive_ && alive_ < maxThreads_) {
    ++alive_;
    threads_.emplace_back([this] { worker(); });
  } else {
    wake_.notify_one();
  }
}

void WorkerPool::worker() {
  std::unique_lock lock(mutex_);
  while (true) {
    bool woke = wake_.wait_for(lock, std::chrono::seconds(10),
                               [this] { return stopping_ || !tasks_.empty(); });
    if (stopping_ && tasks_.empty()) break;
    if (!woke) {
      if (alive_ > minThreads_) break;  // idle for long: shrink (the thread object is joined later)
      continue;
    }
    std::function<void()> task = std::move(tasks_.front());
    tasks_.pop_front();
    ++busy_;
    lock.unlock();
    task();
    lock.lock();
    --busy_;
    if (busy_ == 0 && tasks_.empty()) idle_.notify_all();
  }
  --alive_;
  if (busy_ == 0 && tasks_.empty()) idle_.notify_all();
}

bool WorkerPool::waitIdle(std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  return idle_.wait_for(lock, timeout, [this] { return busy_ == 0 && tasks_.empty(); });
}

std::size_t WorkerPool::threadCount() const {
  std::lock_guard lock(mutex_);
  return alive_;
}

}  // namespace scc::runtime

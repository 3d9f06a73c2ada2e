#include "runtime/TimerService.h"

namespace scc::runtime {

TimerService::TimerService() : thread_([this] { loop(); }) {}

TimerService::~TimerService() { shutdown(); }

void TimerService::shutdown() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void TimerService::schedule(Clock::duration delay, std::function<void()> callback) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    timers_.push(Timer{Clock::now() + delay, sequence_++, std::move(callback)});
  }
  changed_.notify_all();
}

void TimerService::clear() {
  std::lock_guard lock(mutex_);
  timers_ = {};
}

void TimerService::loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    if (timers_.empty()) {
      changed_.wait(lock);
      continue;
    }
    auto deadline = timers_.top().deadline;
    if (Clock::now() < deadline) {
      changed_.wait_until(lock, deadline);
      continue;
    }
    std::function<void()> callback = timers_.top().callback;
    timers_.pop();
    lock.unlock();
    callback();
    lock.lock();
  }
}

}  // namespace scc::runtime

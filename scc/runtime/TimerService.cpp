#include "scc/runtime/TimerService.h"

#include "scc/runtime/StatechartClock.h"

namespace scc::runtime {

namespace {

// Deadlines are kept on the statechart clock (StatechartClock.h), in the time_point type of the
// header; for wall time that is steady_clock itself.
TimerService::Clock::time_point now() {
  return TimerService::Clock::time_point(
      std::chrono::duration_cast<TimerService::Clock::duration>(statechartNow()));
}

// Another clock (simulated time) cannot wake a condition variable: poll it this often.
constexpr auto kForeignClockPoll = std::chrono::milliseconds(1);

}  // namespace

// The thread starts with the first timer: most charts (every remote visit an offerer runs)
// never schedule one, and a thread start and join per chart is most of a short visit's cost.
TimerService::TimerService() = default;

TimerService::~TimerService() {
  shutdown();
}

void TimerService::shutdown() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  // No thread can start from here on (schedule() checks stopping_ under the lock).
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
}

void TimerService::schedule(Clock::duration delay, std::function<void()> callback) {
  {
    std::lock_guard lock(mutex_);
    if (stopping_) return;
    timers_.push(Timer{now() + delay, sequence_++, std::move(callback)});
    if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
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
    if (now() < deadline) {
      if (statechartClockIsWall())
        changed_.wait_until(lock, deadline);
      else
        changed_.wait_for(lock, kForeignClockPoll);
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

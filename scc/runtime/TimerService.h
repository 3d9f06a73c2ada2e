#pragma once
// One thread that runs callbacks at deadlines (ext Timeout, setTimeoutEvent, the Wait state).
// Timers are not cancelled: their callbacks post events that carry the state's visit, and an
// event for a visit that is over is dropped.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <mutex>
#include <queue>
#include <thread>
#include <vector>

namespace scc::runtime {

class TimerService {
 public:
  using Clock = std::chrono::steady_clock;

  TimerService();
  ~TimerService();
  TimerService(const TimerService&) = delete;
  TimerService& operator=(const TimerService&) = delete;

  void schedule(Clock::duration delay, std::function<void()> callback);
  // Drops pending timers (their callbacks never run).
  void clear();
  // Stops the thread (after a callback that is running returns); idempotent.
  void shutdown();

 private:
  struct Timer {
    Clock::time_point deadline;
    std::uint64_t sequence;  // FIFO among equal deadlines
    std::function<void()> callback;
    bool operator>(const Timer& other) const {
      return deadline != other.deadline ? deadline > other.deadline : sequence > other.sequence;
    }
  };
  void loop();

  std::mutex mutex_;
  std::condition_variable changed_;
  std::priority_queue<Timer, std::vector<Timer>, std::greater<>> timers_;
  std::uint64_t sequence_ = 0;
  bool stopping_ = false;
  std::thread thread_;
};

}  // namespace scc::runtime

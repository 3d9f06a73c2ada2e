#pragma once
// The process lock of a statechart level. Every transition takes it once, so the uncontended
// case is the whole point: one atomic exchange to take it and a plain store to release it
// (std::mutex pays a second atomic operation on release, to find waiters to wake). A thread
// that must wait for it (a parent breaking a level that another thread is processing, which
// takes one transition) polls with a growing pause instead of sleeping on a futex.
#include <atomic>
#include <chrono>
#include <thread>

namespace scc::runtime {

class LevelMutex {
 public:
  bool try_lock() noexcept {  // NOLINT(readability-identifier-naming): Lockable
    return !locked_.load(std::memory_order_relaxed) &&
           !locked_.exchange(true, std::memory_order_acquire);
  }
  void lock() noexcept {
    for (int round = 0; !try_lock(); ++round) {
      if (round < 16) {
        std::this_thread::yield();
      } else {
        std::this_thread::sleep_for(std::chrono::microseconds(round < 64 ? 20 : 200));
      }
    }
  }
  void unlock() noexcept { locked_.store(false, std::memory_order_release); }

 private:
  std::atomic<bool> locked_{false};
};

}  // namespace scc::runtime

#pragma once
// The process lock of a statechart level (Instance.h). Every event takes it once, so its cost is
// on the hot path: one compare-and-swap to take it and, where membarrier(2) is available, a plain
// store to release it (AsymmetricFence.h).
//
// The level protocol (Statechart::post) is a Dekker handshake: a poster stores the queue count,
// then tries the lock; the holder releases the lock, then reads the queue count. One of them must
// see the other's store, or the event is lost. A released lock read by a poster's failed
// try_lock() proves nothing when the release was a plain store still in the holder's store
// buffer, so a poster that leaves its event for the holder calls tryLockAfterPosting(), which
// runs the heavy fence and tries once more. Sleeping lockers use the same handshake on waiters_.
// Without membarrier, unlock() is a locked exchange and the heavy fence a seq_cst fence.
#include <atomic>
#include <cstdint>

#include "scc/runtime/AsymmetricFence.h"

namespace scc::runtime {

class LevelMutex {
 public:
  LevelMutex() = default;
  LevelMutex(const LevelMutex&) = delete;
  LevelMutex& operator=(const LevelMutex&) = delete;

  bool try_lock() {  // NOLINT(readability-identifier-naming): Lockable
    std::uint32_t expected = kFree;
    return state_.compare_exchange_strong(expected, kLocked, std::memory_order_seq_cst,
                                          std::memory_order_relaxed);
  }
  void lock() {
    if (!try_lock()) lockContended();
  }
  // Ordered before the caller's next load (the queue count) by the light fence.
  void unlock() {
    if (asymmetricFencesAvailable()) {
      state_.store(kFree, std::memory_order_release);
      lightFence();
    } else {
      state_.exchange(kFree, std::memory_order_seq_cst);
    }
    if (waiters_.load(std::memory_order_seq_cst) != 0) wakeOne();
  }
  // For a poster whose event is already counted in the queue: true if it now holds the lock;
  // false if the holder is certain to see the event when it releases.
  bool tryLockAfterPosting() {
    if (try_lock()) return true;
    if (!asymmetricFencesAvailable()) return false;  // the exchange in unlock() sees us
    // A system call (1-3 us) per event posted to a held level. Spinning first for the holder to
    // finish was tried: it made more posters fence, not fewer (10 threads on one level).
    heavyFence();
    return try_lock();
  }

 private:
  static constexpr std::uint32_t kFree = 0;
  static constexpr std::uint32_t kLocked = 1;

  void lockContended();
  void wakeOne();

  std::atomic<std::uint32_t> state_{kFree};
  std::atomic<std::uint32_t> waiters_{0};  // threads in lockContended()
};

}  // namespace scc::runtime

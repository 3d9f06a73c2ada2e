#pragma once
// The process lock of a statechart level (Instance.h). Every event takes it once; with
// std::mutex that costs glibc's pthread_mutex_trylock/unlock (type dispatch, owner and count
// bookkeeping: ~60 instructions per event). This is the three-state futex mutex of Drepper's
// "Futexes Are Tricky": one compare-and-swap to take it, one exchange to release it.
//
// Both are sequentially consistent read-modify-writes, and that is what the level protocol
// relies on: a poster stores the queue count and then tries the lock; the holder releases the
// lock and then reads the queue count (Statechart::post). A release by a plain store would let
// both miss each other (a lost event; it happened with an earlier version of this lock).
#include <atomic>
#include <cstdint>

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
  void unlock() {
    if (state_.exchange(kFree, std::memory_order_seq_cst) == kContended) wakeOne();
  }

 private:
  static constexpr std::uint32_t kFree = 0;
  static constexpr std::uint32_t kLocked = 1;
  static constexpr std::uint32_t kContended = 2;  // locked, and a thread may sleep on it

  void lockContended();
  void wakeOne();

  std::atomic<std::uint32_t> state_{kFree};
};

}  // namespace scc::runtime

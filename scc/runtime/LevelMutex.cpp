#include "scc/runtime/LevelMutex.h"

#include <linux/futex.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace scc::runtime {

namespace {
long futex(std::atomic<std::uint32_t>& word, int op, std::uint32_t value) {
  static_assert(sizeof(std::atomic<std::uint32_t>) == sizeof(std::uint32_t));
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg): the futex system call has no wrapper
  return syscall(SYS_futex, reinterpret_cast<std::uint32_t*>(&word), op | FUTEX_PRIVATE_FLAG, value,
                 nullptr, nullptr, 0);
}
}  // namespace

void LevelMutex::lockContended() {
  // Count ourselves before sleeping, and fence so that a holder releasing after our next look at
  // the lock sees the count and wakes us. The kernel sleeps only while the lock is still taken;
  // a spurious or early wake-up just tries again.
  waiters_.fetch_add(1, std::memory_order_seq_cst);
  heavyFence();
  while (!try_lock())
    futex(state_, FUTEX_WAIT, kLocked);
  waiters_.fetch_sub(1, std::memory_order_relaxed);
}

void LevelMutex::wakeOne() {
  futex(state_, FUTEX_WAKE, 1);
}

}  // namespace scc::runtime

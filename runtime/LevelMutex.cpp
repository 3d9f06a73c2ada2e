#include "runtime/LevelMutex.h"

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
  // Mark the lock contended before sleeping, so that its holder's unlock() wakes us; a spurious
  // or early wake-up just tries again.
  while (state_.exchange(kContended, std::memory_order_seq_cst) != kFree)
    futex(state_, FUTEX_WAIT, kContended);
}

void LevelMutex::wakeOne() {
  futex(state_, FUTEX_WAKE, 1);
}

}  // namespace scc::runtime

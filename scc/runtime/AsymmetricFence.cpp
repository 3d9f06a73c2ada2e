#include "scc/runtime/AsymmetricFence.h"

#include <cstdlib>

#include <linux/membarrier.h>
#include <sys/syscall.h>
#include <unistd.h>

namespace scc::runtime {

namespace {

long membarrier(int cmd) {
  // NOLINTNEXTLINE(cppcoreguidelines-pro-type-vararg): the system call has no glibc wrapper
  return syscall(SYS_membarrier, cmd, 0U, 0);
}

bool registerMembarrier() {
  // For the tests of the fallback, and for a user who suspects the fast path.
  if (std::getenv("SCC_NO_MEMBARRIER") != nullptr) return false;
  const long commands = membarrier(MEMBARRIER_CMD_QUERY);
  if (commands < 0 || (commands & MEMBARRIER_CMD_PRIVATE_EXPEDITED) == 0) return false;
  return membarrier(MEMBARRIER_CMD_REGISTER_PRIVATE_EXPEDITED) == 0;
}

}  // namespace

// NOLINTNEXTLINE(cppcoreguidelines-avoid-non-const-global-variables,cert-err58-cpp): see the header
const bool detail::gMembarrier = registerMembarrier();

void heavyFence() {
  // Once registered, the command cannot fail (membarrier(2)).
  if (detail::gMembarrier) membarrier(MEMBARRIER_CMD_PRIVATE_EXPEDITED);
}

}  // namespace scc::runtime

#include "scc/runtime/SharedClock.h"

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstring>

namespace scc::runtime {

namespace {
using Slot = std::atomic<std::int64_t>;
// Read-only mappings must do with plain loads: only a lock-free atomic is that.
static_assert(Slot::is_always_lock_free);
constexpr std::size_t kSize = 4096;

std::string systemError(const char* what) {
  return std::string(what) + ": " + std::strerror(errno);
}
}  // namespace

std::unique_ptr<SharedClockWriter> SharedClockWriter::create(std::string& error) {
  // Not close-on-exec: the offerers inherit it.
  int fd = memfd_create("scc-sim-clock", MFD_ALLOW_SEALING);
  if (fd < 0) {
    error = systemError("memfd_create");
    return nullptr;
  }
  void* p = MAP_FAILED;
  if (ftruncate(fd, kSize) == 0)
    p = mmap(nullptr, kSize, PROT_READ | PROT_WRITE, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) {
    error = systemError("the shared clock");
    close(fd);
    return nullptr;
  }
  // Whoever else gets the fd (every child inherits it) can only read it. F_SEAL_FUTURE_WRITE
  // needs Linux 5.1; without it the size seals still hold.
  if (fcntl(fd, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_FUTURE_WRITE | F_SEAL_SEAL) != 0)
    (void)fcntl(fd, F_ADD_SEALS, F_SEAL_SHRINK | F_SEAL_GROW | F_SEAL_SEAL);
  auto* slot = new (p) Slot(0);
  return std::unique_ptr<SharedClockWriter>(new SharedClockWriter(fd, slot));
}

SharedClockWriter::~SharedClockWriter() {
  munmap(slot_, kSize);
  close(fd_);
}

bool installSharedStatechartClock(std::string_view fdText, std::string& error) {
  int fd = -1;
  auto [end, ec] = std::from_chars(fdText.data(), fdText.data() + fdText.size(), fd);
  if (ec != std::errc() || end != fdText.data() + fdText.size() || fd < 0) {
    error = std::string(kSharedClockEnv) + " must be a file descriptor number, not '" +
            std::string(fdText) + "'";
    return false;
  }
  void* p = mmap(nullptr, kSize, PROT_READ, MAP_SHARED, fd, 0);
  if (p == MAP_FAILED) {
    error = systemError((std::string("the simulation's clock (") + kSharedClockEnv + "=" +
                         std::string(fdText) + ")")
                            .c_str());
    return false;
  }
  close(fd);  // the mapping stays, for the rest of the process
  const auto* slot = static_cast<const Slot*>(p);
  setStatechartClock([slot] { return StatechartDuration(slot->load(std::memory_order_acquire)); });
  return true;
}

}  // namespace scc::runtime

#include "scc/runtime/StatechartClock.h"

#include <memory>
#include <mutex>

namespace scc::runtime {

namespace {

std::mutex sourceMutex;
std::shared_ptr<const std::function<StatechartDuration()>> source;  // null: wall time

std::shared_ptr<const std::function<StatechartDuration()>> currentSource() {
  std::lock_guard lock(sourceMutex);
  return source;
}

}  // namespace

StatechartDuration statechartNow() {
  if (auto s = currentSource()) return (*s)();
  return std::chrono::duration_cast<StatechartDuration>(
      std::chrono::steady_clock::now().time_since_epoch());
}

bool statechartClockIsWall() {
  return currentSource() == nullptr;
}

void setStatechartClock(std::function<StatechartDuration()> newSource) {
  auto s = newSource
               ? std::make_shared<const std::function<StatechartDuration()>>(std::move(newSource))
               : nullptr;
  std::lock_guard lock(sourceMutex);
  source = std::move(s);
}

}  // namespace scc::runtime

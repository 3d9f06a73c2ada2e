// Shared by OpenHand and CloseHand: wait in run() until the hand unit says so, or time out.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

#include "scc/runtime/StatechartClock.h"

namespace HandGroup {

// Polls `done` every 2 ms; false when `timeoutMs` passed or `stopped` turned true first.
inline bool waitForHand(int timeoutMs, const std::function<bool()>& done,
                        const std::function<bool()>& stopped) {
  // On the statechart clock: simulated time when scc run drives the simulator.
  const scc::runtime::Deadline deadline{std::chrono::milliseconds(timeoutMs)};
  while (!stopped()) {
    if (done()) return true;
    if (deadline.passed()) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

}  // namespace HandGroup

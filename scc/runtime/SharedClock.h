#pragma once
// The statechart clock of a simulation, shared with the processes it starts (scc run
// --sim-offerers and its offerers): the simulating process publishes its simulated time after
// every step into one 8-byte word of a memfd, and each offerer installs that word as its
// statechart clock (StatechartClock.h). So an offerer's timeouts and Deadlines run on the
// robot's time, as they do in the simulating process, at any --sim-speed. The memfd is inherited
// through fork/exec; its number travels in the environment (kSharedClockEnv).
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

#include "scc/runtime/StatechartClock.h"

namespace scc::runtime {

inline constexpr const char* kSharedClockEnv = "SCC_SIM_CLOCK_FD";

class SharedClockWriter {
 public:
  // Creates the memfd (inheritable) and maps it; null with `error` set when the system refuses.
  static std::unique_ptr<SharedClockWriter> create(std::string& error);
  ~SharedClockWriter();
  SharedClockWriter(const SharedClockWriter&) = delete;
  SharedClockWriter& operator=(const SharedClockWriter&) = delete;

  [[nodiscard]] int fd() const { return fd_; }
  void publish(StatechartDuration now) { slot_->store(now.count(), std::memory_order_release); }

 private:
  SharedClockWriter(int fd, std::atomic<std::int64_t>* slot) : fd_(fd), slot_(slot) {}
  int fd_;
  std::atomic<std::int64_t>* slot_;
};

// Installs the clock a parent published (`fdText`: the memfd's number, from kSharedClockEnv) as
// this process's statechart clock; false with `error` set when it cannot be mapped.
bool installSharedStatechartClock(std::string_view fdText, std::string& error);

}  // namespace scc::runtime

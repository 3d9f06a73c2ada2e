#pragma once
// Internal to the runtime: what the current thread is doing. A thread processing a level
// defers the processing of other levels it posts to until it has released its lock (see
// Statechart.h); a run() thread remembers the visit it belongs to.
#include <cstdint>
#include <vector>

namespace scc::runtime {

class Instance;
class Statechart;
struct Level;

struct PendingDrain {
  Statechart* chart;
  Level* level;
  Instance* parent;  // null for the top level
};

struct DispatchState {
  int depth = 0;  // > 0 while this thread processes (or enters/breaks) a level
  std::vector<PendingDrain> pending;
  const Instance* runInstance = nullptr;  // set while this thread executes a run()
  std::uint64_t runGeneration = 0;
};

DispatchState& dispatchState();

}  // namespace scc::runtime

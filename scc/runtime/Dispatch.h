#pragma once
// Internal to the runtime: what the current thread is doing. A thread processing a level
// defers the processing of other levels it posts to until it has released its lock (see
// Statechart.h); a run() thread remembers the visit it belongs to.
#include <atomic>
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
  // Defers a drain of `level` to this thread's outermost call. A level already due moves to the
  // top instead of being listed twice: a loop of events raised from onEnter never returns to
  // depth 0, so one entry per event would grow without bound.
  void deferDrain(Statechart* chart, Level* level, Instance* parent) {
    for (auto it = pending.begin(); it != pending.end(); ++it) {
      if (it->level == level) {
        if (it + 1 == pending.end()) return;
        pending.erase(it);
        break;
      }
    }
    pending.push_back({chart, level, parent});
  }

  int depth = 0;  // > 0 while this thread processes (or enters/breaks) a level
  std::vector<PendingDrain> pending;
  const Instance* runInstance = nullptr;  // set while this thread executes a run()
  std::uint64_t runGeneration = 0;
  // The chart of this thread's outermost post(): its destructor waits until no thread is in it.
  std::atomic<const Statechart*> inside{nullptr};
};

// The calling thread's state, created on its first use and freed when the thread exits. A plain
// __thread pointer in the initial-exec model: reading it is one instruction, where a
// thread_local object with a destructor costs a call to __tls_get_addr for its guard.
extern __thread DispatchState* gDispatchState __attribute__((tls_model("initial-exec")));
DispatchState& createDispatchState();
inline DispatchState& dispatchState() {
  DispatchState* ds = gDispatchState;
  return ds != nullptr ? *ds : createDispatchState();
}
// Returns when no thread is inside an outermost post() to `chart` any more.
void waitForThreadsInside(const Statechart* chart);

// Marks the calling thread as inside `chart` for the scope of an outermost post(). Two plain
// stores: the destructor learns of the thread through the synchronisation that told it the run
// is over (the result's mutex, a level's lock), so no atomic read-modify-write is needed here.
class InsideChart {
 public:
  InsideChart(DispatchState& ds, const Statechart* chart) : ds_(ds.depth == 0 ? &ds : nullptr) {
    if (ds_ != nullptr) ds.inside.store(chart, std::memory_order_relaxed);  // else nested
  }
  ~InsideChart() {
    if (ds_ != nullptr) ds_->inside.store(nullptr, std::memory_order_release);
  }
  InsideChart(const InsideChart&) = delete;
  InsideChart& operator=(const InsideChart&) = delete;

 private:
  DispatchState* ds_;
};

}  // namespace scc::runtime

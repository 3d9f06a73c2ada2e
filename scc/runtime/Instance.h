#pragma once
// A state instance in the running statechart. The instance tree mirrors the static substate
// tree: each substate slot gets one Instance, created on its first entry and reused on every
// later visit (a new generation per visit), so that steady-state execution allocates nothing.
#include <atomic>
#include <chrono>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scc/runtime/Event.h"
#include "scc/runtime/LevelMutex.h"
#include "scc/runtime/Program.h"
#include "scc/runtime/RingQueue.h"

namespace scc::runtime {

class RemoteStates;
class UserState;
struct DispatchState;

// One parameter table's values; an unset parameter holds std::monostate.
struct ParamValues {
  std::vector<Value> values;
  void resize(std::size_t n) { values.resize(n); }
  [[gnu::always_inline]] void reset() {
    for (Value& v : values)
      v.reset();  // cheap for unset and plain values
  }
};

// The event queue of a state with substates ("a statechart level"). Events are processed in
// order, by one thread at a time; the level's lock is taken top-down only (a parent breaking
// its children), never from a child to its parent.
struct Level {
  std::mutex queueMutex;  // leaf lock: guards `queue` only
  RingQueue<Event> queue;
  std::atomic<std::uint32_t> queued{0};  // queue.size(), readable without the lock
  LevelMutex processMutex;               // held while a thread processes or breaks this level
  // Events that the thread processing this level posts to it (a state raising an event from
  // onEnter: the loop of a counter), queued without queueMutex: only a holder of processMutex
  // touches `own`, and it is empty whenever processMutex is free. An event goes here only
  // while `queue` is empty, so every event in `own` was posted before every event in `queue`
  // and taking `own` first keeps the level's order.
  RingQueue<Event> own;
  // The thread that processes the level's events now (set and cleared by that thread while it
  // holds processMutex): a poster that finds itself here may use `own`.
  std::atomic<const DispatchState*> processor{nullptr};
  // Counters, written only by the thread holding processMutex (so no read-modify-write).
  std::atomic<std::uint64_t> processed{0};
  std::atomic<std::uint64_t> dropped{0};
  void count(std::atomic<std::uint64_t>& c) {
    c.store(c.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  }
};

class Instance {
 public:
  Instance(const StateSpec& spec, Instance* parent, std::uint32_t indexInParent, std::string path);
  ~Instance();
  Instance(const Instance&) = delete;
  Instance& operator=(const Instance&) = delete;

  const StateSpec& spec;
  Instance* const parent;
  const std::uint32_t indexInParent;  // which substate of the parent
  const std::string path;             // "Main/Counter", for traces and messages

  std::atomic<std::uint64_t> generation{0};  // the current (or last) visit
  std::atomic<bool> active{false};
  ParamValues inputs, locals, outputs;
  ParamValues nextInputs;  // staging for mappings into this instance (self-transitions)
  std::uint32_t activeChild = kNone;
  std::unique_ptr<UserState> user;
  std::unique_ptr<Level> level;  // states with substates
  std::mutex paramMutex;         // taken around parameter access when the state has a run()
  bool userEntered = false;      // onEnter was called this visit, so onExit/onBreak are due
  // Remote visits (RemoteStates): this instance stands for a state running in another process.
  std::atomic<bool> remote{false};
  std::atomic<bool> remoteDone{false};
  std::uint64_t remoteHandle = 0;
  RemoteStates* remoteVia = nullptr;  // who runs the visit: the chart's RemoteStates, or in-process
  std::mutex conditionMutex;          // guards conditionHandles (run() may install)
  std::vector<std::uint64_t> conditionHandles;  // conditions installed for this visit
  std::chrono::steady_clock::time_point enteredAt;

  // The instance of substate `index`, created on first use.
  Instance& child(std::uint32_t index) {
    return children_[index] ? *children_[index] : createChild(index);
  }
  // Calls f on every child instance created so far (for counters; call when quiescent).
  template <typename F>
  void forEachChild(F&& f) const {
    for (const auto& c : children_) {
      if (c) f(*c);
    }
  }
  [[nodiscard]] Instance* activeChildInstance() const {
    return activeChild == kNone ? nullptr : children_[activeChild].get();
  }
  [[nodiscard]] bool isVisit(std::uint64_t g) const {
    return active.load(std::memory_order_acquire) &&
           generation.load(std::memory_order_acquire) == g;
  }

 private:
  Instance& createChild(std::uint32_t index);
  std::vector<std::unique_ptr<Instance>> children_;
};

}  // namespace scc::runtime

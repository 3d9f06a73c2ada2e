#pragma once
// Executes a Program (paper section 3): enters the top state with its inputs, processes events
// level by level, and ends when the top state reaches an end state (or fails, or is stopped).
//
// Concurrency: every statechart level (a state with substates) has a queue and a process lock.
// The thread that posts an event processes it at once when the level is free (no thread
// hand-off); events posted while a thread is processing are queued and processed after the
// current transition (run to completion). Level locks are only ever taken top-down, and a
// thread never processes a parent while it holds a child's lock, so there is no deadlock.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scc/runtime/Event.h"
#include "scc/runtime/Instance.h"
#include "scc/runtime/Program.h"
#include "scc/runtime/RemoteStates.h"
#include "scc/runtime/StatechartContext.h"
#include "scc/runtime/TimerService.h"
#include "scc/runtime/WorkerPool.h"

namespace scc::runtime {

class StateLibrary;
class Trace;
class EntryHook;
class VisitRunner;

struct RunResult {
  enum class Outcome { Finished, Failed, TimedOut, Stopped };
  Outcome outcome = Outcome::Stopped;
  std::string endState;  // the end state reached (or the event the top state raised itself)
  std::string event;     // the event the top state raised
  std::string reason;    // why it failed
  std::vector<std::pair<std::string, Value>> outputs;
  double durationMs = 0;
  [[nodiscard]] bool ok() const { return outcome == Outcome::Finished; }
};

// Optional services a run may have: observers for DataField mappings and conditions.
class DatafieldSource {
 public:
  virtual ~DatafieldSource() = default;
  // The current value of "Observer.channel.datafield", or nullopt.
  [[nodiscard]] virtual std::optional<Value> read(std::string_view datafield) const = 0;
};

// The state a condition is installed for: its path (for the history) and its input and local
// parameters (for `$name` arguments); also states without a user class install conditions.
struct ConditionOwner {
  std::string statePath;
  std::function<std::optional<Value>(std::string_view name)>
      parameter;  // nullopt: no such parameter
};

class ConditionService {
 public:
  virtual ~ConditionService() = default;
  // Installs the condition for a state's visit; `fire` posts the event. Returns a handle.
  virtual std::uint64_t install(const ConditionSpec& spec, const ConditionOwner& owner,
                                std::function<void()> fire, std::string& error) = 0;
  virtual void remove(std::uint64_t handle) = 0;
};

class Statechart {
 public:
  explicit Statechart(std::shared_ptr<const Program> program,
                      const ComponentDirectory* components = nullptr);
  ~Statechart();
  Statechart(const Statechart&) = delete;
  Statechart& operator=(const Statechart&) = delete;

  void setTrace(Trace* trace) {
    trace_ = trace;
    updatePlainPath();
  }
  // Breakpoints (EntryHook.h); set before the run starts.
  void setEntryHook(EntryHook* hook) {
    entryHook_ = hook;
    updatePlainPath();
  }
  void setDatafieldSource(const DatafieldSource* source) { datafields_ = source; }
  void setConditionService(ConditionService* service) { conditions_ = service; }
  // States of groups that run in other processes are entered through this (see RemoteStates.h).
  void setRemoteStates(RemoteStates* remote) {
    remote_ = remote;
    updatePlainPath();
  }
  // Where DynamicRemoteStates find their targets (compiled on demand); without a library they
  // fail when entered.
  void setStateLibrary(StateLibrary* library) { library_ = library; }
  // Called once when the run ends by itself (an end state of the top state, or its Failure),
  // not after stop(). It runs on the thread that ended the run, inside the chart: report the
  // result from it, but do not destroy the chart there.
  void setFinishedCallback(std::function<void(const RunResult&)> f) { onFinished_ = std::move(f); }

  // Enters the top state. Inputs not given take their defaults for the profile; a required
  // input that has neither makes the top state fail.
  void start(const std::vector<std::pair<std::string, Value>>& inputs);
  // Waits for the end of the run; on timeout the chart is broken (onBreak) and TimedOut.
  RunResult wait(std::optional<std::chrono::milliseconds> timeout = std::nullopt);
  // Breaks the running chart (Ctrl-C, timeout); returns at once if it is over.
  void stop(RunResult::Outcome why = RunResult::Outcome::Stopped);
  [[nodiscard]] bool finished() const;

  // Posts an event; thread-safe. Processes it on the calling thread when its level is free.
  void post(Event&& event);
  // Posts `event` as raised by the top state's active substate: the caller of a remote visit
  // sends events to it this way. False if the top state has no active substate or no such
  // event is known; an event that arrives after that substate was left is dropped.
  bool postToActiveSubstate(std::string_view event, EventParameters params);
  // Installs a condition from user code (installConditionFor<E>); throws if it cannot.
  void installCondition(Instance& i, std::uint64_t generation, EventId event,
                        const std::string& expression);

  [[nodiscard]] const Program& program() const { return *program_; }
  [[nodiscard]] Instance& root() { return *root_; }
  StatechartContext& context(const GroupRuntime& group);
  WorkerPool& pool() { return pool_; }
  TimerService& timers() { return timers_; }
  [[nodiscard]] Trace* trace() const { return trace_; }

  // Counters, for tests and benchmarks.
  // Counters, for tests and benchmarks; exact when no event is being processed.
  [[nodiscard]] std::uint64_t eventsProcessed() const;
  [[nodiscard]] std::uint64_t eventsDropped() const;

 private:
  friend class UserState;
  Level& levelOf(const Instance& source);
  void drainPending();
  void postForVisit(Instance& i, std::uint64_t generation, EventId event);
  void drain(Level& level, Instance* parent);
  void processQueue(Level& level, Instance* parent);
  void handBackOwn(Level& level);  // Level::own into the front of Level::queue
  void dispatch(Level& level, Instance* parent, Event& e);
  void process(Level& level, Instance& parent, Event& e);
  void processTop(Event& e);
  void takeTransition(Instance& parent, Instance& source, const TransitionSpec& t, const Event& e);
  void plainLeafTransition(Instance& parent, Instance& source, const TransitionSpec& t,
                           const Event& e);
  void unhandledFailure(Instance& parent, Instance& source, const Event& e);
  // `error`: why mapping its inputs failed (it is entered, then fails); enter() adds its own.
  // `inputsProven`: the mappings are known to set every input with its type (Program.h).
  void enter(Instance& i, std::string& error, bool inputsProven = false);
  void enterChildren(Instance& i);
  void leave(Instance& i, bool broken);
  void resetParameters(Instance& i);
  void removeConditions(Instance& i);
  // Entering: defaults for unset inputs, then the required ones and the types are checked.
  void checkInputs(Instance& i, std::string& error) const;
  static void applyDefaults(const ParamTable& table, ParamValues& values);
  void fail(Instance& i, std::uint64_t generation, std::string reason);
  // Copies that fail (a conversion, a datafield) say why in `error`.
  [[gnu::always_inline]] void copy(const std::vector<Copy>& copies, Instance& parent,
                                   Instance* source, const Event* e, ParamValues& target,
                                   std::string& error);
  [[nodiscard]] const Value* sourceValue(const Copy& c, Instance& parent, Instance* source,
                                         const Event* e) const;
  // kProven: into the target's inputs, of a transition with targetInputsProven.
  template <bool kProven = false>
  [[gnu::always_inline]] void copyProven(const std::vector<Copy>& copies, Instance& parent,
                                         Instance& source, const Event& e, ParamValues& target);
  void copySlow(const Copy& c, Instance& parent, Instance* source, const Event* e,
                ParamValues& target, std::string& error);
  void startRun(Instance& i, std::uint64_t generation);
  void enterRemote(Instance& i, std::uint64_t generation);
  void visitRemote(Instance& i, std::uint64_t generation, RemoteStates& via,
                   const std::string& group, const std::string& state,
                   const RemoteStates::Parameters& inputs);
  void enterDynamic(Instance& i, std::uint64_t generation);
  [[nodiscard]] std::string dynamicMismatch(const Instance& i, const StateSpec& target,
                                            const std::string& name) const;
  RemoteStates& localVisits();
  void remoteFinished(Instance& i, std::uint64_t generation, const std::string& event,
                      std::vector<std::pair<std::string, Value>> outputs,
                      const std::string& reason);
  // Installs a condition for a visit of `i`; returns why it could not be installed ("" if it was).
  std::string addCondition(Instance& i, std::uint64_t generation, const ConditionSpec& spec);
  void drop(Level& level, const Event& e, const char* why);

  std::shared_ptr<const Program> program_;
  const ComponentDirectory* components_;
  std::unique_ptr<Instance> root_;
  Level top_;  // the level that processes the top state's own events
  std::vector<std::unique_ptr<StatechartContext>> contexts_;
  std::mutex contextsMutex_;
  Trace* trace_ = nullptr;
  EntryHook* entryHook_ = nullptr;
  const DatafieldSource* datafields_ = nullptr;
  ConditionService* conditions_ = nullptr;
  RemoteStates* remote_ = nullptr;
  // No trace, no remote states: plain leaves take the short path. Cached for the hot path;
  // only the two setters change what it derives from.
  bool plainPath_ = true;
  void updatePlainPath() {
    plainPath_ = trace_ == nullptr && remote_ == nullptr && entryHook_ == nullptr;
  }
  StateLibrary* library_ = nullptr;
  std::function<void(const RunResult&)> onFinished_;

  // > 0 while stop() runs (see there).
  std::atomic<int> stopping_{0};
  mutable std::mutex resultMutex_;
  std::condition_variable resultChanged_;
  std::optional<RunResult> result_;
  std::chrono::steady_clock::time_point started_;

  // Declared last: destroyed first, so no run() or timer outlives the instances.
  TimerService timers_;
  WorkerPool pool_;
  // Dynamic targets of groups that are not remote run here; destroyed before the pool, as
  // their visits report into this chart's instances.
  std::mutex localVisitsMutex_;
  std::unique_ptr<VisitRunner> localVisits_;
};

}  // namespace scc::runtime

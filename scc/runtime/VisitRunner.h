#pragma once
// Runs visits of states in this process, each as its own Statechart with the visited state as
// its top state: what a RemoteStateOfferer does for its callers (scc/wire), and where a
// DynamicRemoteState's target runs when its group is not remote. It is a RemoteStates, so the
// executor enters such a state exactly as it enters one in another process.
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <mutex>
#include <thread>

#include "scc/runtime/Event.h"
#include "scc/runtime/RemoteStates.h"
#include "scc/runtime/StatechartContext.h"
#include "scc/runtime/WorkerPool.h"

namespace scc::runtime {

class ConditionService;
class Statechart;
class StateLibrary;
class Trace;
class TraceTap;
struct RunResult;

class VisitRunner : public RemoteStates {
 public:
  explicit VisitRunner(StateLibrary& library, const ComponentDirectory* components = nullptr);
  ~VisitRunner() override;  // breaks the visits still running (their onBreak runs)
  VisitRunner(const VisitRunner&) = delete;
  VisitRunner& operator=(const VisitRunner&) = delete;

  // Where the visits' own RemoteStates go (an offerer's groups that run elsewhere).
  void setRemoteStates(RemoteStates* remote) { remote_ = remote; }
  // Where the visits install their conditions (the observers' process, over Ice); before the
  // first visit.
  void setConditionService(ConditionService* conditions) { conditions_ = conditions; }

  [[nodiscard]] bool isRemote(const std::string& /*group*/) const override { return false; }
  std::uint64_t enter(const std::string& group, const std::string& state, const Parameters& inputs,
                      Done done) override;
  // The visit's chart reports what it has active (its own states and those of its remote
  // visits) to `progress` on every change, in order.
  std::uint64_t enterWatched(const std::string& group, const std::string& state,
                             const Parameters& inputs, Done done,
                             const Progress& progress) override;
  void breakVisit(std::uint64_t handle) override;

  // Posts `event` to the visit's top state as if its active substate raised it (events sent
  // to a remote instance by its caller). False if the visit is over or knows no such event;
  // an event that arrives after the substate changed is dropped by the executor.
  bool post(std::uint64_t handle, const std::string& event, EventParameters params);
  // Breaks every visit (the caller went away, or shutdown).
  void breakAll();
  [[nodiscard]] std::size_t activeVisits() const;

 private:
  struct Visit {
    // A watched visit's trace with no file, and the tap that tells the progress (VisitRunner.cpp);
    // before the chart, which uses them until it is destroyed.
    std::unique_ptr<TraceTap> tap;
    std::unique_ptr<Trace> trace;
    std::unique_ptr<Statechart> chart;
    Done done;
    // A visit entered from inside another chart's processing starts on the pool; a break that
    // comes first must keep it from starting at all.
    std::mutex startMutex;
    bool started = false;
    bool broken = false;
  };
  void start(const std::shared_ptr<Visit>& visit, const Parameters& inputs);
  void finished(std::uint64_t handle, const RunResult& result);
  void retire(std::shared_ptr<Visit> visit);
  void reap();

  StateLibrary& library_;
  const ComponentDirectory* components_;
  RemoteStates* remote_ = nullptr;
  ConditionService* conditions_ = nullptr;

  mutable std::mutex mutex_;
  std::uint64_t next_ = 0;
  std::map<std::uint64_t, std::shared_ptr<Visit>> visits_;

  // Threads inside finished(): an owner that is told the end by `done` may destroy the runner
  // at once, while that thread still has the visit to retire; the destructor waits for them.
  std::mutex reportingMutex_;
  std::condition_variable reportingDone_;
  int reporting_ = 0;

  // A chart that ended is destroyed on this thread, not on the one that ended it: that thread
  // is still inside the chart's code when the end is reported (so it waits for the start to
  // return and a grace period).
  std::mutex graveMutex_;
  std::condition_variable graveChanged_;
  std::deque<std::pair<std::chrono::steady_clock::time_point, std::shared_ptr<Visit>>> grave_;
  bool stopping_ = false;
  std::thread reaper_;
  WorkerPool starters_{0, 64};
};

}  // namespace scc::runtime

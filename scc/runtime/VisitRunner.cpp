#include "scc/runtime/VisitRunner.h"

#include <set>

#include "scc/runtime/Dispatch.h"
#include "scc/runtime/StateLibrary.h"
#include "scc/runtime/Statechart.h"
#include "scc/runtime/Trace.h"

namespace scc::runtime {

namespace {
// How long an ended chart waits before it is destroyed: the thread that reported its end
// returns through a few more instructions of the chart's code after the report.
constexpr auto kGrace = std::chrono::milliseconds(20);

// A watched visit's states: its own, and those its own remote visits report, told as one list
// on every change. Under one lock, so that reports from parallel states arrive in order.
class ProgressTap : public TraceTap {
 public:
  explicit ProgressTap(RemoteStates::Progress progress) : progress_(std::move(progress)) {}
  void entered(const std::string& path) override {
    std::lock_guard lock(mutex_);
    own_.insert(path);
    report();
  }
  void left(const std::string& path) override {
    std::lock_guard lock(mutex_);
    own_.erase(path);
    remote_.erase(path);
    report();
  }
  bool wantsRecord(std::string_view /*kind*/, std::string_view /*path*/) override { return false; }
  void record(std::string /*line*/) override {}
  void remoteActive(const std::string& path, std::vector<std::string> active) override {
    std::lock_guard lock(mutex_);
    if (!own_.contains(path)) return;  // left meanwhile
    remote_[path] = std::move(active);
    report();
  }

 private:
  void report() {
    std::vector<std::string> all(own_.begin(), own_.end());
    for (const auto& [path, active] : remote_) {
      for (const std::string& p : active)
        if (p != path) all.push_back(p);  // the remote state itself is one of own_
    }
    progress_(std::move(all));
  }
  RemoteStates::Progress progress_;
  std::mutex mutex_;
  std::set<std::string> own_;
  std::map<std::string, std::vector<std::string>> remote_;
};

}  // namespace

VisitRunner::VisitRunner(StateLibrary& library, const ComponentDirectory* components)
    : library_(library), components_(components), reaper_([this] { reap(); }) {}

VisitRunner::~VisitRunner() {
  breakAll();
  {
    std::unique_lock lock(reportingMutex_);
    reportingDone_.wait(lock, [this] { return reporting_ == 0; });
  }
  {
    std::lock_guard lock(graveMutex_);
    stopping_ = true;
  }
  graveChanged_.notify_all();
  reaper_.join();
}

std::uint64_t VisitRunner::enter(const std::string& group, const std::string& state,
                                 const Parameters& inputs, Done done) {
  return enterWatched(group, state, inputs, std::move(done), {});
}

std::uint64_t VisitRunner::enterWatched(const std::string& group, const std::string& state,
                                        const Parameters& inputs, Done done,
                                        const Progress& progress) {
  auto program = library_.program(group, state);
  std::uint64_t handle = 0;
  auto visit = std::make_shared<Visit>();
  {
    std::lock_guard lock(mutex_);
    handle = ++next_;
  }
  if (!program) {
    done("Failure", {}, program.error().message);
    return handle;
  }
  visit->chart = std::make_unique<Statechart>(*program, components_);
  visit->done = std::move(done);
  Statechart& chart = *visit->chart;
  if (progress) {
    visit->tap = std::make_unique<ProgressTap>(progress);
    visit->trace = std::make_unique<Trace>(chart.program());
    visit->trace->setTap(visit->tap.get());
    chart.setTrace(visit->trace.get());
  }
  chart.setRemoteStates(remote_);
  if (conditions_ != nullptr) chart.setConditionService(conditions_);
  chart.setStateLibrary(&library_);
  chart.setFinishedCallback([this, handle](const RunResult& r) { finished(handle, r); });
  {
    std::lock_guard lock(mutex_);
    visits_.emplace(handle, visit);
  }
  if (dispatchState().depth == 0) {
    start(visit, inputs);  // may end (and report) before it returns
  } else {
    // Entered while this thread processes another chart (a dynamic state's target): starting
    // here would drain that chart's pending levels from inside its own transition.
    starters_.submit([this, visit, inputs] { start(visit, inputs); });
  }
  return handle;
}

void VisitRunner::start(const std::shared_ptr<Visit>& visit, const Parameters& inputs) {
  std::lock_guard lock(visit->startMutex);
  if (visit->broken) return;
  visit->started = true;
  visit->chart->start(inputs);
}

void VisitRunner::finished(std::uint64_t handle, const RunResult& r) {
  {
    std::lock_guard lock(reportingMutex_);
    ++reporting_;
  }
  // Last: told under the lock, so that the destructor goes on only once this thread is done
  // with the runner.
  struct Reported {
    VisitRunner& runner;
    ~Reported() {
      std::lock_guard lock(runner.reportingMutex_);
      --runner.reporting_;
      runner.reportingDone_.notify_all();
    }
  } reported{*this};
  std::shared_ptr<Visit> visit;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;  // broken meanwhile: nothing is reported
    visit = std::move(it->second);
    visits_.erase(it);
  }
  bool ok = r.outcome == RunResult::Outcome::Finished;
  visit->done(ok ? r.event : std::string("Failure"), r.outputs, r.reason);
  retire(std::move(visit));
}

void VisitRunner::breakVisit(std::uint64_t handle) {
  std::shared_ptr<Visit> visit;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;
    visit = std::move(it->second);
    visits_.erase(it);
  }
  {
    std::lock_guard lock(visit->startMutex);
    visit->broken = true;
    if (visit->started)
      visit->chart->stop(RunResult::Outcome::Stopped);  // onBreak runs, leaf first
  }
  retire(std::move(visit));
}

bool VisitRunner::post(std::uint64_t handle, const std::string& event, EventParameters params) {
  std::shared_ptr<Visit> visit;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return false;
    visit = it->second;
  }
  return visit->chart->postToActiveSubstate(event, std::move(params));
}

void VisitRunner::breakAll() {
  std::vector<std::uint64_t> handles;
  {
    std::lock_guard lock(mutex_);
    for (const auto& [h, v] : visits_)
      handles.push_back(h);
  }
  for (std::uint64_t h : handles)
    breakVisit(h);
}

std::size_t VisitRunner::activeVisits() const {
  std::lock_guard lock(mutex_);
  return visits_.size();
}

void VisitRunner::retire(std::shared_ptr<Visit> visit) {
  {
    std::lock_guard lock(graveMutex_);
    grave_.emplace_back(std::chrono::steady_clock::now() + kGrace, std::move(visit));
  }
  graveChanged_.notify_one();
}

void VisitRunner::reap() {
  std::unique_lock lock(graveMutex_);
  while (true) {
    if (grave_.empty()) {
      if (stopping_) return;
      graveChanged_.wait(lock);
      continue;
    }
    // Each chart waits out its own grace, also at shutdown: the deadlines grow along the queue,
    // so a shutdown waits at most one grace in all, not one per chart that ended.
    if (std::chrono::steady_clock::now() < grave_.front().first) {
      graveChanged_.wait_until(lock, grave_.front().first);
      continue;
    }
    std::shared_ptr<Visit> visit = std::move(grave_.front().second);
    grave_.pop_front();
    lock.unlock();
    {
      std::lock_guard started(visit->startMutex);  // a start that reported the end has returned
      visit->chart.reset();  // joins its timer thread and waits for its run() threads
    }
    lock.lock();
  }
}

}  // namespace scc::runtime

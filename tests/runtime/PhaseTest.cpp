// Phases: onEnter, then the initial substate (recursively), then run; leaving breaks the
// active substates leaf first (onBreak, falling back to onExit) before the state's onExit.
#include <algorithm>
#include <mutex>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

struct Log {
  std::mutex mutex;
  std::vector<std::string> entries;
  std::vector<std::thread::id> threads;
  void add(const std::string& e) {
    std::lock_guard lock(mutex);
    entries.push_back(e);
    threads.push_back(std::this_thread::get_id());
  }
  std::vector<std::string> phases() {
    std::lock_guard lock(mutex);
    return entries;
  }
  void clear() {
    std::lock_guard lock(mutex);
    entries.clear();
    threads.clear();
  }
  long indexOf(const std::string& e) {
    std::lock_guard lock(mutex);
    auto it = std::find(entries.begin(), entries.end(), e);
    return it == entries.end() ? -1 : it - entries.begin();
  }
};
Log* gLog = nullptr;

class Outer : public runtime::UserState {
  void onEnter() override { gLog->add("Outer.onEnter"); }
  void run() override { gLog->add("Outer.run"); }
  void onBreak() override { gLog->add("Outer.onBreak"); }
  void onExit() override { gLog->add("Outer.onExit"); }
};
class Inner : public runtime::UserState {
  void onEnter() override { gLog->add("Inner.onEnter"); }
  void onBreak() override { gLog->add("Inner.onBreak"); }
  void onExit() override { gLog->add("Inner.onExit"); }
};
class Leaf : public runtime::UserState {
  void onEnter() override { gLog->add("Leaf.onEnter"); }
  void run() override {
    gLog->add("Leaf.run.started");
    while (!isRunningTaskStopped())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    gLog->add("Leaf.run.stopped");
  }
  void onBreak() override { gLog->add("Leaf.onBreak"); }
  void onExit() override { gLog->add("Leaf.onExit"); }
};
// Overrides onExit only: breaking it calls onExit.
class ExitOnlyLeaf : public runtime::UserState {
  void onExit() override { gLog->add("ExitOnlyLeaf.onExit"); }
};

class Phases : public ::testing::Test {
 protected:
  Phases() {
    gLog = &log;
    h.registry.add<Outer>("PhaseGroup", "PhaseOuter");
    h.registry.add<Inner>("PhaseGroup", "PhaseInner");
  }
  ~Phases() override { gLog = nullptr; }
  Log log;
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
};

TEST_F(Phases, EnterTopDownThenRunAndBreakLeafFirst) {
  h.registry.add<Leaf>("PhaseGroup", "PhaseLeaf");
  // A run() whose visit is over before a pool thread picks it up is skipped, and under load
  // (TSan, a busy CI) Inner's 30 ms timeout can come first: then there is no order of run()s
  // to check, and the chart runs again.
  runtime::RunResult r;
  bool bothRan = false;
  for (int attempt = 0; attempt < 10 && !bothRan; ++attempt) {
    log.clear();
    r = h.run("PhaseGroup", "PhaseOuter");
    bothRan = log.indexOf("Outer.run") >= 0 && log.indexOf("Leaf.run.started") >= 0;
  }
  ASSERT_TRUE(bothRan) << "in 10 runs, the run() threads never started within Inner's timeout";
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Interrupted");  // Inner's 30 ms timeout interrupted the running leaf

  std::vector<std::string> coordination;
  for (const std::string& e : log.phases()) {
    if (e.find(".run") == std::string::npos) coordination.push_back(e);
  }
  EXPECT_EQ(coordination,
            (std::vector<std::string>{"Outer.onEnter", "Inner.onEnter", "Leaf.onEnter",
                                      "Leaf.onBreak", "Inner.onExit", "Outer.onExit"}));
  EXPECT_GT(log.indexOf("Outer.run"), log.indexOf("Leaf.onEnter"))
      << "run starts after the substates are entered";
  EXPECT_GE(log.indexOf("Leaf.run.stopped"), 0) << "run() saw isRunningTaskStopped()";
}

TEST_F(Phases, BreakFallsBackToOnExit) {
  h.registry.add<ExitOnlyLeaf>("PhaseGroup", "PhaseLeaf");
  runtime::RunResult r = h.run("PhaseGroup", "PhaseOuter");
  ASSERT_TRUE(r.ok()) << r.reason;
  std::vector<std::string> p = log.phases();
  p.erase(std::remove(p.begin(), p.end(), "Outer.run"), p.end());
  EXPECT_EQ(p, (std::vector<std::string>{"Outer.onEnter", "Inner.onEnter", "ExitOnlyLeaf.onExit",
                                         "Inner.onExit", "Outer.onExit"}));
}

TEST_F(Phases, StatesWithoutRunNeverLeaveTheCallingThread) {
  // No class here overrides run(): everything happens on the thread that starts the chart and
  // on the timer thread that fires the timeout, and the worker pool never starts a thread.
  runtime::StateRegistry plain;
  h.registry.add<ExitOnlyLeaf>("PhaseGroup", "PhaseLeaf");
  launch::BuildOptions options;
  options.registry = &plain;
  plain.add<Inner>("PhaseGroup", "PhaseInner");
  auto program = launch::buildProgram(h.ws, h.group("PhaseGroup"), "PhaseOuter", options);
  ASSERT_TRUE(program) << program.error().message;
  auto chartOwner = std::make_unique<runtime::Statechart>(*program);
  runtime::Statechart& chart = *chartOwner;
  chart.start({});
  {
    std::lock_guard lock(log.mutex);
    ASSERT_FALSE(log.threads.empty());
    EXPECT_EQ(log.threads.front(), std::this_thread::get_id())
        << "Inner.onEnter ran on the starting thread";
  }
  runtime::RunResult r = chart.wait(std::chrono::seconds(10));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(chart.pool().threadCount(), 0U);
}

}  // namespace
}  // namespace scc

// Events from many threads at one level: each transition is taken exactly once, events for a
// visit that is over are dropped, and the trace says so.
#include <atomic>
#include <fstream>
#include <mutex>
#include <set>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/Trace.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

constexpr int kThreads = 10;
constexpr int kEventsPerThread = 10000;  // 100k in all

struct Visits {
  std::mutex mutex;
  std::vector<std::pair<std::string, std::uint64_t>> entered;  // (path, visit)
};
Visits* gVisits = nullptr;

class CountingIdle : public runtime::UserState {
  void onEnter() override {
    // The visit of this state: the instance's generation, read through the public API (an
    // event sent now carries it).
    std::lock_guard lock(gVisits->mutex);
    gVisits->entered.emplace_back(getStatePath(), 0);
  }
};

class Concurrency : public ::testing::Test {
 protected:
  Concurrency() {
    gVisits = &visits;
    h.registry.add<CountingIdle>("RaceGroup", "Idle");
  }
  ~Concurrency() override { gVisits = nullptr; }
  std::size_t entries(const std::string& path) {
    std::lock_guard lock(visits.mutex);
    return static_cast<std::size_t>(std::count_if(visits.entered.begin(), visits.entered.end(),
                                                  [&](const auto& e) { return e.first == path; }));
  }
  static runtime::Event eventFor(runtime::Statechart& chart, runtime::Instance& source,
                                 const char* name) {
    runtime::Event e;
    e.id = *chart.program().findEvent(name);
    e.source = &source;
    e.generation = source.generation.load();
    return e;
  }
  Visits visits;
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
};

TEST_F(Concurrency, ManyThreadsOneVisitOneTransition) {
  auto chartOwner = std::make_unique<runtime::Statechart>(h.program("RaceGroup", "RaceTop"));
  runtime::Statechart& chart = *chartOwner;
  chart.start({});
  runtime::Instance& a = *chart.root().activeChildInstance();
  ASSERT_EQ(a.path, "RaceTop/A");
  std::atomic<bool> go{false};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      while (!go.load())
        std::this_thread::yield();
      for (int k = 0; k < kEventsPerThread; ++k)
        chart.post(eventFor(chart, a, "Go"));
    });
  }
  runtime::Event first = eventFor(chart, a, "Go");  // every thread targets this visit of A
  go = true;
  for (auto& t : threads)
    t.join();
  EXPECT_EQ(entries("RaceTop/B"), 1U) << "A -> B must be taken exactly once";
  EXPECT_EQ(chart.eventsProcessed(), 1U);
  EXPECT_EQ(chart.eventsDropped(), static_cast<std::uint64_t>(kThreads * kEventsPerThread - 1));
  (void)first;
  runtime::Instance& b = *chart.root().activeChildInstance();
  chart.post(eventFor(chart, b, "Stop"));
  runtime::RunResult r = chart.wait(std::chrono::seconds(10));
  EXPECT_TRUE(r.ok()) << r.reason;
}

TEST_F(Concurrency, SelfLoopTakesOneTransitionPerVisit) {
  auto chartOwner = std::make_unique<runtime::Statechart>(h.program("RaceGroup", "RaceTop"));
  runtime::Statechart& chart = *chartOwner;
  chart.start({});
  chart.post(eventFor(chart, *chart.root().activeChildInstance(), "Go"));  // A -> B
  std::atomic<bool> go{false};
  std::atomic<std::uint64_t> sent{0};
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      while (!go.load())
        std::this_thread::yield();
      for (int k = 0; k < kEventsPerThread; ++k) {
        // Each thread aims at B's visit as it sees it now: B --Go--> B starts a new visit.
        runtime::Instance& b = chart.root().child(1);
        chart.post(eventFor(chart, b, "Go"));
        sent.fetch_add(1);
      }
    });
  }
  go = true;
  for (auto& t : threads)
    t.join();
  std::uint64_t processed = chart.eventsProcessed() - 1;  // minus A -> B
  EXPECT_EQ(processed + chart.eventsDropped(), sent.load())
      << "every event is processed or dropped";
  EXPECT_EQ(entries("RaceTop/B"), processed + 1)
      << "one visit of B per processed event, plus the first";
  EXPECT_GT(processed, 0U);
  chart.post(eventFor(chart, chart.root().child(1), "Stop"));
  EXPECT_TRUE(chart.wait(std::chrono::seconds(10)).ok());
}

TEST_F(Concurrency, EventForALeftStateIsDroppedAndTraced) {
  auto program = h.program("RaceGroup", "RaceTop");
  std::string path = ::testing::TempDir() + "/scc-dropped-trace.jsonl";
  runtime::Trace trace(path, *program);
  ASSERT_TRUE(trace.ok());
  auto chartOwner = std::make_unique<runtime::Statechart>(program);
  runtime::Statechart& chart = *chartOwner;
  chart.setTrace(&trace);
  chart.start({});
  runtime::Instance& a = *chart.root().activeChildInstance();
  runtime::Event stale = eventFor(chart, a, "Stop");  // for this visit of A
  chart.post(eventFor(chart, a, "Go"));               // A is left
  chart.post(std::move(stale));                       // too late: dropped
  EXPECT_EQ(chart.eventsDropped(), 1U);
  EXPECT_EQ(chart.root().activeChildInstance()->path, "RaceTop/B")
      << "the stale Stop did not end the run";
  EXPECT_FALSE(chart.finished());
  chart.stop();
  std::ifstream in(path);
  std::string line;
  int dropped = 0;
  while (std::getline(in, line)) {
    if (line.find("\"event.dropped\"") != std::string::npos &&
        line.find("\"Stop\"") != std::string::npos && line.find("RaceTop/A") != std::string::npos) {
      ++dropped;
    }
  }
  EXPECT_EQ(dropped, 1);
}

}  // namespace
}  // namespace scc

// A RemoteState whose group runs elsewhere goes through the RemoteStates interface: its inputs
// go out, its end event and outputs come back, a dead process is a Failure, and breaking the
// parent breaks the remote visit; a live view follows what a watched visit has active.
#include <gmock/gmock.h>

#include <atomic>
#include <future>
#include <mutex>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/RemoteStates.h"
#include "scc/runtime/StateLibrary.h"
#include "scc/runtime/Trace.h"
#include "scc/runtime/VisitRunner.h"

namespace scc {
namespace {

using runtime::RemoteStates;
using runtime::RunResult;
using runtime::Value;

// Stands in for another process: answers from its own thread after a few milliseconds.
class FakeOfferer : public RemoteStates {
 public:
  enum class Mode { Answer, Die, Hang };
  explicit FakeOfferer(Mode mode) : mode_(mode) {}
  ~FakeOfferer() override {
    for (auto& t : threads_)
      t.join();
  }
  bool isRemote(const std::string& group) const override { return group == "RemoteCalleeGroup"; }
  std::uint64_t enter(const std::string& group, const std::string& state, const Parameters& inputs,
                      Done done) override {
    entered = group + "/" + state;
    int n = 0;
    for (const auto& [name, v] : inputs) {
      if (name == "n") n = *v.get<std::int32_t>();
    }
    if (mode_ == Mode::Hang) return 7;
    threads_.emplace_back([this, n, done] {
      std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (mode_ == Mode::Answer) done("Done", {{"doubled", Value(std::int32_t{2 * n})}}, "");
      if (mode_ == Mode::Die) done("Failure", {}, "the offerer of RemoteCalleeGroup died");
    });
    return 7;
  }
  // As an offerer of a watched visit: reports what the visit has active ("Doubler/Inner", in
  // the visit's own paths), then ends it.
  std::uint64_t enterWatched(const std::string& group, const std::string& state,
                             const Parameters& inputs, Done done,
                             const Progress& progress) override {
    watched = true;
    return enter(group, state, inputs, [progress, done](auto&&... args) {
      progress({"Doubler", "Doubler/Inner"});
      done(args...);
    });
  }
  void breakVisit(std::uint64_t handle) override { broken = handle; }

  std::string entered;
  bool watched = false;
  std::atomic<std::uint64_t> broken{0};

 private:
  Mode mode_;
  std::vector<std::thread> threads_;
};

RunResult runWith(test::RuntimeHarness& h, FakeOfferer& offerer) {
  auto chart = std::make_unique<runtime::Statechart>(h.program("RemoteCallerGroup", "RemoteTop"));
  chart->setRemoteStates(&offerer);
  chart->start({});
  return chart->wait(std::chrono::seconds(10));
}

TEST(RemoteStates, InputsGoOutAndOutputsReachTheParent) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Answer);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(offerer.entered, "RemoteCalleeGroup/Doubler");
  EXPECT_EQ(r.endState, "Success");
  ASSERT_NE(test::output(r, "result"), nullptr);
  EXPECT_EQ(*test::output(r, "result")->get<std::int32_t>(), 42);
  EXPECT_EQ(offerer.broken.load(), 0U);
}

TEST(RemoteStates, ADeadOffererIsAFailureInTheParent) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Die);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Failed") << "the Failure transition of the parent was taken";
}

TEST(RemoteStates, LeavingTheParentBreaksTheRemoteVisit) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Hang);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "TooSlow");
  EXPECT_EQ(offerer.broken.load(), 7U) << "breakVisit was called with the visit's handle";
}

// What a live view is told (runtime::TraceTap): here only the remote visits' states.
class RemoteTap : public runtime::TraceTap {
 public:
  void entered(const std::string& /*path*/) override {}
  void left(const std::string& /*path*/) override {}
  bool wantsRecord(std::string_view /*kind*/, std::string_view /*path*/) override { return false; }
  void record(std::string /*line*/) override {}
  void remoteActive(const std::string& path, std::vector<std::string> active) override {
    std::lock_guard lock(mutex);
    reports.emplace_back(path, std::move(active));
  }
  std::mutex mutex;
  std::vector<std::pair<std::string, std::vector<std::string>>> reports;
};

TEST(RemoteStates, ALiveViewIsToldAWatchedVisitsStatesUnderTheRemoteStatesPath) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Answer);
  auto program = h.program("RemoteCallerGroup", "RemoteTop");
  runtime::Trace trace(*program);
  RemoteTap tap;
  trace.setTap(&tap);
  runtime::Statechart chart(program);
  chart.setTrace(&trace);
  chart.setRemoteStates(&offerer);
  chart.start({});
  RunResult r = chart.wait(std::chrono::seconds(10));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Success");
  EXPECT_TRUE(offerer.watched) << "a chart with a live view watches its remote visits";
  std::lock_guard lock(tap.mutex);
  ASSERT_EQ(tap.reports.size(), 1U);
  EXPECT_EQ(tap.reports[0].first, "RemoteTop/Guard/Work");
  EXPECT_THAT(tap.reports[0].second,
              ::testing::ElementsAre("RemoteTop/Guard/Work", "RemoteTop/Guard/Work/Inner"));
}

TEST(RemoteStates, WithoutALiveViewNoVisitIsWatched) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer offerer(FakeOfferer::Mode::Answer);
  RunResult r = runWith(h, offerer);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_FALSE(offerer.watched);
}

// The harness's states as an offerer's library.
class HarnessLibrary : public runtime::StateLibrary {
 public:
  explicit HarnessLibrary(test::RuntimeHarness& h) : h_(h) {}
  Expected<std::shared_ptr<const runtime::Program>> program(std::string_view group,
                                                            std::string_view state,
                                                            bool /*publicOnly*/) override {
    return std::shared_ptr<const runtime::Program>(
        h_.program(std::string(group), std::string(state)));
  }
  [[nodiscard]] std::string groupOfOfferer(std::string_view /*proxyName*/) const override {
    return {};
  }

 private:
  test::RuntimeHarness& h_;
};

// What an offerer sends for a watched visit: the visit's own states and, merged in, those its
// own remote visits report, on every change.
TEST(VisitRunner, AWatchedVisitReportsItsStatesAndThoseOfItsRemoteVisits) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  FakeOfferer farther(FakeOfferer::Mode::Answer);
  HarnessLibrary library(h);
  std::mutex mutex;
  std::vector<std::vector<std::string>> reports;
  std::promise<std::string> ended;
  {
    runtime::VisitRunner runner(library);
    runner.setRemoteStates(&farther);
    runner.enterWatched(
        "RemoteCallerGroup", "RemoteTop", {},
        [&](const std::string& event, const RemoteStates::Parameters&, const std::string&) {
          ended.set_value(event);
        },
        [&](std::vector<std::string> active) {
          std::lock_guard lock(mutex);
          reports.push_back(std::move(active));
        });
    auto end = ended.get_future();
    ASSERT_EQ(end.wait_for(std::chrono::seconds(10)), std::future_status::ready);
    EXPECT_EQ(end.get(), "Success");
  }
  std::lock_guard lock(mutex);
  EXPECT_THAT(reports, ::testing::Contains(std::vector<std::string>{"RemoteTop", "RemoteTop/Guard",
                                                                    "RemoteTop/Guard/Work"}));
  EXPECT_THAT(reports, ::testing::Contains(std::vector<std::string>{"RemoteTop", "RemoteTop/Guard",
                                                                    "RemoteTop/Guard/Work",
                                                                    "RemoteTop/Guard/Work/Inner"}));
  EXPECT_TRUE(farther.watched) << "a watched visit watches its own remote visits";
}

}  // namespace
}  // namespace scc

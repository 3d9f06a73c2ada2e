// The shipped examples run to the end state their README promises (with the plugins scc
// ships; example user code is tested through scc run in tests/cli/run).
#include <atomic>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/PluginLoader.h"

namespace scc {
namespace {

class Examples : public ::testing::Test {
 protected:
  Examples() {
    std::string error;
    auto utility = runtime::findPlugin("SccUtility", runtime::pluginSearchPath({}));
    if (!utility || !runtime::loadPlugin(*utility, h.registry, error)) {
      ADD_FAILURE() << "SccUtility plugin not found: " << error;
    }
  }
  test::RuntimeHarness h{{test::example("CounterLoop"), test::example("TableHeight"),
                          test::example("BreakHierarchy")}};
};

TEST_F(Examples, CounterLoopCountsWithoutCxx) {
  runtime::RunResult r =
      h.run("CounterLoopGroup", "CountTo", {{"max", runtime::Value(std::int32_t{25})}});
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Done");
  ASSERT_NE(test::output(r, "count"), nullptr);
  EXPECT_EQ(*test::output(r, "count")->get<std::int32_t>(), 25);
}

TEST_F(Examples, ProfilesChooseDifferentDefaults) {
  runtime::RunResult sim = h.run("TableHeightGroup", "ApproachTable", {}, std::chrono::seconds(10),
                                 "TableHeightSimulation");
  runtime::RunResult real =
      h.run("TableHeightGroup", "ApproachTable", {}, std::chrono::seconds(10), "TableHeightReal");
  ASSERT_TRUE(sim.ok()) << sim.reason;
  ASSERT_TRUE(real.ok()) << real.reason;
  EXPECT_EQ(*test::output(sim, "PlaceHeight")->get<float>(), 900.0F);
  EXPECT_EQ(*test::output(real, "PlaceHeight")->get<float>(), 800.0F);
}

TEST_F(Examples, ConfigurationMergesAlongTheProfileTree) {
  const model::Group* g = h.ws.findGroup("TableHeightGroup");
  ASSERT_NE(g, nullptr);
  auto sim = launch::mergedProperties(*g, {"Root", "TableHeightRobot", "TableHeightSimulation"});
  auto real = launch::mergedProperties(*g, {"Root", "TableHeightRobot", "TableHeightReal"});
  EXPECT_EQ(sim["ArmarX.TableHeightGroupRemoteStateOfferer.RobotName"], "ArmarSimulated");
  EXPECT_EQ(real["ArmarX.TableHeightGroupRemoteStateOfferer.RobotName"], "Armar");
}

TEST_F(Examples, TimeoutAtTheTopBreaksTheRunningLeaves) {
  runtime::RunResult r = h.run("BreakHierarchyGroup", "Mission");
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Aborted");
  EXPECT_LT(r.durationMs, 5000) << "the 600 s Wait was broken, not waited for";
}

// The counter loop raises each event from onEnter, so start() itself runs the whole loop. A stop
// from another thread (Ctrl-C, --timeout-ms) must still take effect at once, with the states
// broken, not when the loop would have ended.
TEST_F(Examples, ALoopRaisedFromOnEnterStopsFromAnotherThread) {
  auto chart = std::make_unique<runtime::Statechart>(h.program("CounterLoopGroup", "CountTo"));
  std::atomic<bool> started{false};
  std::thread runner([&] {
    started = true;
    chart->start({{"max", runtime::Value(std::int32_t{2'000'000'000})}});  // ~8 min at full speed
  });
  while (!started)
    std::this_thread::yield();
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  auto before = std::chrono::steady_clock::now();
  chart->stop(runtime::RunResult::Outcome::Stopped);
  runner.join();  // start() returns once the loop has let go
  auto took = std::chrono::steady_clock::now() - before;
  runtime::RunResult r = chart->wait(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Stopped) << r.reason;
  EXPECT_LT(std::chrono::duration_cast<std::chrono::milliseconds>(took).count(), 2000)
      << "the stop waited for the loop";
  EXPECT_GT(chart->eventsProcessed(), 100U) << "the loop did not run before the stop";
}

}  // namespace
}  // namespace scc

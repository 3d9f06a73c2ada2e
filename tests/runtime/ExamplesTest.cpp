// The shipped examples run to the end state their README promises (with the plugins scc
// ships; example user code is tested through scc run in tests/cli/run).
#include "RuntimeHarness.h"
#include "scc/runtime/PluginLoader.h"

namespace scc {
namespace {

class Examples : public ::testing::Test {
protected:
  Examples() {
    std::string error;
    auto utility = runtime::findPlugin("SccUtility", {}, runtime::pluginSearchPath({}));
    if (!utility || !runtime::loadPlugin(*utility, h.registry, error)) {
      ADD_FAILURE() << "SccUtility plugin not found: " << error;
    }
  }
  test::RuntimeHarness h{{test::example("CounterLoop"), test::example("TableHeight"), test::example("BreakHierarchy")}};
};

TEST_F(Examples, CounterLoopCountsWithoutCxx) {
  runtime::RunResult r = h.run("CounterLoopGroup", "CountTo", {{"max", runtime::Value(std::int32_t{25})}});
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Done");
  ASSERT_NE(test::output(r, "count"), nullptr);
  EXPECT_EQ(*test::output(r, "count")->get<std::int32_t>(), 25);
}

TEST_F(Examples, ProfilesChooseDifferentDefaults) {
  runtime::RunResult sim = h.run("TableHeightGroup", "ApproachTable", {}, std::chrono::seconds(10), "TableHeightSimulation");
  runtime::RunResult real = h.run("TableHeightGroup", "ApproachTable", {}, std::chrono::seconds(10), "TableHeightReal");
  ASSERT_TRUE(sim.ok()) << sim.reason;
  ASSERT_TRUE(real.ok()) << real.reason;
  EXPECT_EQ(*test::output(sim, "PlaceHeight")->get<float>(), 900.0F);
  EXPECT_EQ(*test::output(real, "PlaceHeight")->get<float>(), 800.0F);
}

TEST_F(Examples, ConfigurationMergesAlongTheProfileTree) {
  const model::Group* g = h.ws.findGroup("TableHeightGroup");
  ASSERT_NE(g, nullptr);
  auto sim = runtime::mergedProperties(*g, {"Root", "TableHeightRobot", "TableHeightSimulation"});
  auto real = runtime::mergedProperties(*g, {"Root", "TableHeightRobot", "TableHeightReal"});
  EXPECT_EQ(sim["ArmarX.TableHeightGroupRemoteStateOfferer.RobotName"], "ArmarSimulated");
  EXPECT_EQ(real["ArmarX.TableHeightGroupRemoteStateOfferer.RobotName"], "Armar");
}

TEST_F(Examples, TimeoutAtTheTopBreaksTheRunningLeaves) {
  runtime::RunResult r = h.run("BreakHierarchyGroup", "Mission");
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Aborted");
  EXPECT_LT(r.durationMs, 5000) << "the 600 s Wait was broken, not waited for";
}

}  // namespace
}  // namespace scc

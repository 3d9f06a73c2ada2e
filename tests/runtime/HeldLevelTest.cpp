// An event posted to a level while another thread holds that level's lock without processing
// it (while it enters the first states at start, or breaks them at stop) is queued for the
// holder, which must see to it when it lets go. Before, such an event waited for the next post
// to the same level: a remote visit that ended just while its caller's chart was starting left
// the run hanging (the Planning example, about once in 500 runs under load).
#include <atomic>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

runtime::Statechart* gChart = nullptr;

// Posts the top state's own end event from a second thread and waits until that post has
// returned, so that it happens while this thread still holds the top level.
void postTopEndFromAnotherThread() {
  runtime::Statechart& chart = *gChart;
  std::thread poster([&chart] {
    runtime::Event e;
    e.id = *chart.program().findEvent("Success");
    e.source = &chart.root();
    e.generation = chart.root().generation.load();
    chart.post(std::move(e));
  });
  poster.join();
}

class PostsOnEnter : public runtime::UserState {
  void onEnter() override { postTopEndFromAnotherThread(); }
};

class PostsOnBreak : public runtime::UserState {
  void onBreak() override { postTopEndFromAnotherThread(); }
};

class HeldLevel : public ::testing::Test {
 protected:
  ~HeldLevel() override { gChart = nullptr; }
  std::unique_ptr<runtime::Statechart> makeChart() {
    auto chart = std::make_unique<runtime::Statechart>(h.program("PlainGroup", "PlainTop"));
    gChart = chart.get();
    return chart;
  }
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
};

TEST_F(HeldLevel, AnEventPostedWhileStartHoldsTheTopLevelIsProcessed) {
  h.registry.add<PostsOnEnter>("PlainGroup", "PlainLeaf");
  auto chart = makeChart();
  chart->start({{"n", runtime::Value(std::int32_t{1})}});
  // Nothing else posts: without the deferred drain the run would never end.
  runtime::RunResult r = chart->wait(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Finished) << r.reason;
  EXPECT_EQ(r.event, "Success");
  EXPECT_EQ(chart->eventsProcessed(), 1U);
  EXPECT_EQ(chart->eventsDropped(), 0U);
}

TEST_F(HeldLevel, AnEventPostedWhileStopHoldsTheTopLevelIsDroppedAndCounted) {
  h.registry.add<PostsOnBreak>("PlainGroup", "PlainLeaf");
  auto chart = makeChart();
  chart->start({{"n", runtime::Value(std::int32_t{1})}});
  ASSERT_FALSE(chart->finished());
  chart->stop();  // breaks A, whose onBreak posts the top's end event
  runtime::RunResult r = chart->wait(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Stopped) << "the late end event won";
  EXPECT_EQ(chart->eventsDropped(), 1U) << "the event must be dropped and counted, not left queued";
  EXPECT_EQ(chart->eventsProcessed(), 0U);
}

}  // namespace
}  // namespace scc

// The thread that processes a level queues the events it raises there (a state emitting from
// onEnter) without the queue's lock; they must still come after events other threads queued
// before them. Here B's onEnter has a second thread post Stop, waits for it, then emits Go:
// Stop must win (the run ends in Done), and the Go for the B that Stop left is dropped.
#include <atomic>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/RingQueue.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

std::atomic<int> gEnteredB{0};

class StopThenGo : public runtime::UserState {
  void onEnter() override {
    if (getStatePath() != "RaceTop/B" || gEnteredB.fetch_add(1) != 0) return;
    std::thread other([this] { sendEvent("Stop"); });  // queued: this thread holds the level
    other.join();
    sendEvent("Go");  // after Stop, so B -> B must not happen
  }
};

TEST(EventOrder, AnEventRaisedWhileProcessingComesAfterOneQueuedBefore) {
  gEnteredB = 0;
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  h.registry.add<StopThenGo>("RaceGroup", "Idle");
  auto chart = std::make_unique<runtime::Statechart>(h.program("RaceGroup", "RaceTop"));
  chart->start({});
  runtime::Instance& a = *chart->root().activeChildInstance();
  ASSERT_EQ(a.path, "RaceTop/A");
  runtime::Event go;
  go.id = *chart->program().findEvent("Go");
  go.source = &a;
  go.generation = a.generation.load();
  chart->post(std::move(go));  // this thread processes the level: A -> B, B's onEnter
  runtime::RunResult r = chart->wait(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Finished) << r.reason;
  EXPECT_EQ(r.event, "Success") << "Stop, queued first, must be taken first";
  EXPECT_EQ(gEnteredB.load(), 1) << "B was entered again: Go overtook Stop";
  EXPECT_EQ(chart->eventsDropped(), 1U) << "the Go for the B that Stop left";
}

// The hand-back of those events on a stop puts them before the queue's, in their order, across
// the ring's wrap-around and growth.
TEST(EventOrder, PushFrontKeepsTheOrderAcrossWrapAndGrowth) {
  runtime::RingQueue<int> q;
  for (int k = 0; k < 10; ++k)
    q.push(int{k});
  for (int k = 0; k < 10; ++k)
    EXPECT_EQ(q.pop(), k);
  for (int k = 100; k < 120; ++k)
    q.push(int{k});  // wraps around, then grows past 16
  for (int k = 99; k >= 90; --k)
    q.pushFront(int{k});
  ASSERT_EQ(q.size(), 30U);
  for (int k = 90; k < 120; ++k)
    EXPECT_EQ(q.pop(), k);
  EXPECT_TRUE(q.empty());
}

}  // namespace
}  // namespace scc

// Transitions between leaves without user code take a short path (Statechart::
// plainLeafTransition) when the builder proved that their mappings set every input of the
// target with its type. These tests pin down what that path must still do: map, reset, drop
// events for left visits, take each transition once under concurrency, and fall back to the
// checked path when the proof does not hold (an optional parent input without a default).
#include <thread>

#include "RuntimeHarness.h"

namespace scc {
namespace {

using runtime::Instance;
using runtime::Value;

class PlainLeaves : public ::testing::Test {
 protected:
  void start(const std::vector<std::pair<std::string, Value>>& inputs) {
    chart = std::make_unique<runtime::Statechart>(h.program("PlainGroup", "PlainTop"));
    chart->start(inputs);
  }
  Instance& leaf(std::uint32_t index) { return chart->root().child(index); }  // 0: A, 1: B
  void post(Instance& source, const char* event) {
    runtime::Event e;
    e.id = *chart->program().findEvent(event);
    e.source = &source;
    e.generation = source.generation.load();
    chart->post(std::move(e));
  }
  static const std::int32_t* x(const Instance& i) {
    return i.inputs.values.at(0).get<std::int32_t>();
  }
  // The int in a one-parameter table (PlainLeaf's local `count`, output `out`), or -100 unset.
  static std::int32_t defaultOf(const runtime::ParamValues& values) {
    const std::int32_t* v = values.values.at(0).get<std::int32_t>();
    return v != nullptr ? *v : -100;
  }

  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  std::unique_ptr<runtime::Statechart> chart;
};

TEST_F(PlainLeaves, MappingsArriveAndTheLeftStateIsReset) {
  start({{"n", Value(std::int32_t{7})}});
  Instance& a = leaf(0);
  ASSERT_TRUE(a.active.load());
  ASSERT_NE(x(a), nullptr);
  EXPECT_EQ(*x(a), 1);  // the start state's Value mapping

  for (const runtime::TransitionSpec& t : chart->program().top()->transitions) {
    if (t.from == 0 && t.to == 1) {
      EXPECT_TRUE(t.betweenPlainLeaves) << "A -> B takes the short path";
    }
  }
  EXPECT_EQ(defaultOf(a.locals), 5);  // PlainLeaf's local and output defaults
  EXPECT_EQ(defaultOf(a.outputs), 9);
  a.outputs.values.at(0) = Value(std::int32_t{42});  // as a visit's own writes would

  post(a, "Go");  // A -> B maps the parent's n
  Instance& b = leaf(1);
  EXPECT_FALSE(a.active.load());
  EXPECT_FALSE(a.inputs.values.at(0).isSet()) << "A's input must be reset when A is left";
  EXPECT_FALSE(a.locals.values.at(0).isSet()) << "A's local must be reset when A is left";
  EXPECT_FALSE(a.outputs.values.at(0).isSet()) << "A's output must be reset when A is left";
  ASSERT_TRUE(b.active.load());
  ASSERT_NE(x(b), nullptr);
  EXPECT_EQ(*x(b), 7);
  EXPECT_EQ(defaultOf(b.locals), 5) << "entering B on the short path sets its defaults";
  EXPECT_EQ(defaultOf(b.outputs), 9);

  std::uint64_t visit = b.generation.load();
  b.locals.values.at(0) = Value(std::int32_t{-1});
  post(b, "Go");  // B -> B: a new visit with the Value mapping
  EXPECT_EQ(b.generation.load(), visit + 1);
  ASSERT_NE(x(b), nullptr);
  EXPECT_EQ(*x(b), 2);
  EXPECT_EQ(defaultOf(b.locals), 5) << "the new visit does not see the old visit's local";
  EXPECT_FALSE(b.nextInputs.values.at(0).isSet()) << "the staging slots must be left unset";

  post(b, "Stop");
  runtime::RunResult r = chart->wait(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Finished) << r.reason;
  EXPECT_EQ(r.endState, "Done");
  EXPECT_EQ(chart->eventsDropped(), 0U);
}

TEST_F(PlainLeaves, AnEventForALeftVisitIsDropped) {
  start({{"n", Value(std::int32_t{3})}});
  Instance& a = leaf(0);
  runtime::Event stale;
  stale.id = *chart->program().findEvent("Go");
  stale.source = &a;
  stale.generation = a.generation.load();
  post(a, "Go");                  // A is left
  chart->post(std::move(stale));  // for the visit of A that is over
  EXPECT_EQ(chart->eventsDropped(), 1U);
  EXPECT_TRUE(leaf(1).active.load());
  chart->stop();
}

// B -> A maps the optional input `opt`, which has no default: nothing proves that x gets a
// value, so entering A checks it, and the run fails naming the state and the input.
TEST_F(PlainLeaves, AnUnprovenMappingIsStillChecked) {
  start({{"n", Value(std::int32_t{3})}});
  post(leaf(0), "Go");
  post(leaf(1), "Back");
  runtime::RunResult r = chart->wait(std::chrono::seconds(5));
  EXPECT_EQ(r.outcome, runtime::RunResult::Outcome::Failed);
  EXPECT_NE(r.reason.find("required input 'x'"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("PlainTop/A"), std::string::npos) << r.reason;
}

TEST_F(PlainLeaves, WithTheOptionalInputGivenTheSameTransitionMapsIt) {
  start({{"n", Value(std::int32_t{3})}, {"opt", Value(std::int32_t{11})}});
  post(leaf(0), "Go");
  post(leaf(1), "Back");
  ASSERT_TRUE(leaf(0).active.load());
  ASSERT_NE(x(leaf(0)), nullptr);
  EXPECT_EQ(*x(leaf(0)), 11);
  chart->stop();
}

// Threads race to post Go for B's current visit: every visit is left by exactly one of them
// (B -> B), all other events for it are dropped, and nothing is lost or taken twice.
TEST_F(PlainLeaves, ManyThreadsEachVisitIsLeftOnce) {
  start({{"n", Value(std::int32_t{3})}});
  post(leaf(0), "Go");
  Instance& b = leaf(1);
  std::uint64_t first = b.generation.load();
  constexpr int kThreads = 8;
  constexpr int kEventsPerThread = 5000;
  std::vector<std::thread> threads;
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int k = 0; k < kEventsPerThread; ++k)
        post(b, "Go");
    });
  }
  for (auto& t : threads)
    t.join();
  std::uint64_t processed = chart->eventsProcessed();
  std::uint64_t dropped = chart->eventsDropped();
  EXPECT_EQ(processed + dropped, 1U + kThreads * kEventsPerThread);  // and A's Go
  EXPECT_EQ(b.generation.load() - first, processed - 1) << "one new visit per processed Go";
  EXPECT_TRUE(b.active.load());
  ASSERT_NE(x(b), nullptr);
  EXPECT_EQ(*x(b), processed > 1 ? 2 : 3);
  chart->stop();
}

}  // namespace
}  // namespace scc

// Conditions on observer datafields: literals evaluated after each sensor update, only truth
// changes travel to the handler, a term fires when it becomes true, and conditions go away
// when their state is left.
#include <atomic>
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/observers/LocalConditionHandler.h"

namespace scc {
namespace {

using runtime::ConditionSpec;
using runtime::LocalConditionHandler;
using runtime::ObserverBase;
using runtime::Value;

ConditionSpec spec(const std::string& expression) {
  auto term = model::parseConditionTerm(expression);
  if (!term) throw std::runtime_error(term.error().message);
  return ConditionSpec{0, expression, std::move(*term)};
}

void waitFor(const std::atomic<int>& value, int expected) {
  for (int i = 0; i < 2000 && value.load() < expected; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

struct TwoObservers {
  TwoObservers() {
    a = std::make_shared<ObserverBase>("ForceTorqueObserver");
    b = std::make_shared<ObserverBase>("ObjectMemoryObserver");
    force = a->declare("forces", "TCP R", Value(0.0));
    distance = b->declare("hand", "distance", Value(100.0));
    handler.addObserver(a);
    handler.addObserver(b);
  }
  std::shared_ptr<ObserverBase> a, b;
  std::uint32_t force = 0, distance = 0;
  LocalConditionHandler handler;
};

TEST(Conditions, OrOverTwoObserversFiresOnceWhenEitherBecomesTrue) {
  TwoObservers o;
  std::atomic<int> fired{0};
  std::string error;
  auto id = o.handler.install(
      spec("ForceTorqueObserver.forces.\"TCP R\" larger(5) || "
           "ObjectMemoryObserver.hand.distance smaller(10)"),
      runtime::ConditionOwner{}, [&] { ++fired; }, error);
  ASSERT_NE(id, 0U) << error;
  o.a->set(o.force, Value(6.0));
  o.a->publish();
  waitFor(fired, 1);
  EXPECT_EQ(fired.load(), 1);
  o.b->set(o.distance, Value(5.0));  // the other literal too: the term was true already
  o.b->publish();
  o.a->set(o.force, Value(7.0));
  o.a->publish();
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(fired.load(), 1) << "fires once, on becoming true";
  o.a->set(o.force, Value(0.0));
  o.a->publish();
  o.b->set(o.distance, Value(50.0));
  o.b->publish();  // both false now
  o.b->set(o.distance, Value(1.0));
  o.b->publish();  // true again through the other observer
  waitFor(fired, 2);
  EXPECT_EQ(fired.load(), 2);
  o.handler.remove(id);
  EXPECT_EQ(o.a->installedCount(), 0U);
  EXPECT_EQ(o.b->installedCount(), 0U);
}

TEST(Conditions, OnlyTruthChangesTravel) {
  TwoObservers o;
  std::string error;
  std::vector<std::uint64_t> ids;
  for (int k = 0; k < 1000; ++k) {
    ids.push_back(o.handler.install(
        spec("ForceTorqueObserver.forces.\"TCP R\" larger(" + std::to_string(k + 10) + ")"),
        runtime::ConditionOwner{}, [] {}, error));
    ASSERT_NE(ids.back(), 0U) << error;
  }
  for (int step = 0; step < 100; ++step) {
    o.a->set(o.force, Value(1.0 + step * 0.01));  // changes, but no literal's truth does
    EXPECT_EQ(o.a->publish(), 0U);
  }
  EXPECT_EQ(o.handler.messages(), 0U);
  o.a->set(o.force, Value(15.5));  // literals 10..15 become true: six messages
  EXPECT_EQ(o.a->publish(), 6U);
  EXPECT_EQ(o.handler.messages(), 6U);
  for (auto id : ids)
    o.handler.remove(id);
}

TEST(Conditions, UnknownObserverOrDatafieldIsAClearError) {
  TwoObservers o;
  std::string error;
  EXPECT_EQ(
      o.handler.install(
          spec("ForceTorqueObserverr.forces.x larger(1)"), runtime::ConditionOwner{}, [] {}, error),
      0U);
  EXPECT_NE(error.find("did you mean 'ForceTorqueObserver'"), std::string::npos) << error;
  EXPECT_EQ(o.handler.install(
                spec("ForceTorqueObserver.forces.\"TCP L\" larger(1)"), runtime::ConditionOwner{},
                [] {}, error),
            0U);
  EXPECT_NE(error.find("has no datafield 'forces.TCP L'"), std::string::npos) << error;
  EXPECT_EQ(o.handler.active(), 0U);
}

TEST(Conditions, ExtConditionFiresTheStatesEventAndIsRemovedOnLeaving) {
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
  LocalConditionHandler handler;
  auto sensor = std::make_shared<ObserverBase>("Sensor");
  auto other = std::make_shared<ObserverBase>("Other");
  std::uint32_t level = sensor->declare("values", "level", Value(0.0F));
  other->declare("values", "alarm", Value(false));
  handler.addObserver(sensor);
  handler.addObserver(other);
  auto chart = std::make_unique<runtime::Statechart>(h.program("ConditionGroup", "WatchTop"));
  chart->setConditionService(&handler);
  chart->setDatafieldSource(&handler);
  chart->start({{"threshold", Value(3.5F)}});
  EXPECT_EQ(handler.active(), 1U) << "installed on entering Watch";
  sensor->set(level, Value(2.0F));
  sensor->publish();
  EXPECT_FALSE(chart->finished());
  sensor->set(level, Value(4.0F));  // above $threshold (3.5, an input of the state)
  sensor->publish();
  runtime::RunResult r = chart->wait(std::chrono::seconds(10));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Success");
  EXPECT_EQ(handler.active(), 0U) << "removed when Watch was left";
  auto history = handler.history();
  ASSERT_EQ(history.size(), 1U);
  EXPECT_EQ(history[0].state, "WatchTop/Watch");
  EXPECT_GE(history[0].firedAt, 0);
  EXPECT_GE(history[0].removedAt, history[0].firedAt);
}

}  // namespace
}  // namespace scc

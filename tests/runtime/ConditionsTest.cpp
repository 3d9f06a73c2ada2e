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

TEST(Conditions, TheViewShowsEachLiteralsTruthAndARemovedConditionsLastOnes) {
  TwoObservers o;
  std::string error;
  runtime::ConditionOwner owner{"Top/Grasp", [](std::string_view name) -> std::optional<Value> {
                                  if (name == "limit") return Value(5.0);
                                  return std::nullopt;
                                }};
  std::atomic<int> fired{0};
  auto id = o.handler.install(
      spec("ForceTorqueObserver.forces.\"TCP R\" larger($limit) && "
           "!ObjectMemoryObserver.hand.distance smaller(10)"),
      owner, [&] { ++fired; }, error);
  ASSERT_NE(id, 0U) << error;
  auto view = o.handler.view();
  ASSERT_EQ(view.installed.size(), 1U);
  EXPECT_TRUE(view.removed.empty());
  const auto& c = view.installed[0];
  EXPECT_EQ(c.id, id);
  ASSERT_TRUE(c.shape);
  EXPECT_EQ(c.shape->state, "Top/Grasp");
  EXPECT_EQ(c.shape->term.literals.size(), 2U);
  ASSERT_EQ(c.shape->args.size(), 2U);
  EXPECT_EQ(c.shape->args[0], std::vector<Value>{Value(5.0)}) << "$limit as installed";
  EXPECT_EQ(c.truths, (std::vector<bool>{false, false}));
  EXPECT_FALSE(c.value);
  EXPECT_EQ(c.fired, 0U);
  EXPECT_LT(c.firedAt, 0);
  EXPECT_LT(c.removedAt, 0);
  EXPECT_LE(c.installedAt, view.now);

  o.a->set(o.force, Value(6.0));  // the force literal becomes true, and so the term
  o.a->publish();
  view = o.handler.view();
  ASSERT_EQ(view.installed.size(), 1U);
  EXPECT_EQ(view.installed[0].truths, (std::vector<bool>{true, false}));
  EXPECT_TRUE(view.installed[0].value);
  EXPECT_EQ(view.installed[0].fired, 1U);
  EXPECT_GE(view.installed[0].firedAt, view.installed[0].installedAt);
  waitFor(fired, 1);

  o.b->set(o.distance, Value(5.0));  // the negated literal becomes true: the term false
  o.b->publish();
  view = o.handler.view();
  EXPECT_EQ(view.installed[0].truths, (std::vector<bool>{true, true}));
  EXPECT_FALSE(view.installed[0].value);

  o.handler.remove(id);  // its state is left
  view = o.handler.view();
  EXPECT_TRUE(view.installed.empty()) << "gone from what is installed";
  ASSERT_EQ(view.removed.size(), 1U);
  EXPECT_EQ(view.removed[0].id, id);
  EXPECT_EQ(view.removed[0].truths, (std::vector<bool>{true, true})) << "its last truths";
  EXPECT_EQ(view.removed[0].fired, 1U);
  EXPECT_GE(view.removed[0].removedAt, view.removed[0].firedAt);

  // A condition that could not be installed is in neither; only the newest removed are kept.
  EXPECT_EQ(o.handler.install(spec("NoObserver.c.d larger(1)"), owner, [] {}, error), 0U);
  for (std::size_t k = 0; k < LocalConditionHandler::kKeptRemoved + 4; ++k) {
    auto more = o.handler.install(
        spec("ObjectMemoryObserver.hand.distance larger(1)"), owner, [] {}, error);
    ASSERT_NE(more, 0U) << error;
    EXPECT_EQ(o.handler.view().installed.size(), 1U);
    o.handler.remove(more);
    id = more;
  }
  view = o.handler.view();
  EXPECT_TRUE(view.installed.empty());
  ASSERT_EQ(view.removed.size(), LocalConditionHandler::kKeptRemoved);
  EXPECT_EQ(view.removed.back().id, id);
  EXPECT_EQ(view.removed.back().truths, std::vector<bool>{true}) << "distance 5 > 1";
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
  auto view = handler.view();
  EXPECT_TRUE(view.installed.empty());
  ASSERT_EQ(view.removed.size(), 1U);
  EXPECT_EQ(view.removed[0].shape->state, "WatchTop/Watch");
  EXPECT_EQ(view.removed[0].truths, (std::vector<bool>{true, false})) << "level > 3.5, no alarm";
  EXPECT_TRUE(view.removed[0].value);
}

}  // namespace
}  // namespace scc

// Box 1 of the paper: a condition over two observers joined with || fires exactly once, when the
// first of its literals becomes true, whichever that is; the second one becoming true later, or
// the other one flickering while the term stays true, fires nothing more. The term is built with
// the user-code API (runtime::Literal, operator||) and installed the way installConditionFor<E>()
// installs it: rendered to the <Conditions> syntax, parsed, handed to the condition handler. The
// world is stepped by the test, so every observer update happens at a known step.
#include <atomic>
#include <chrono>
#include <thread>

#include "SimTestSupport.h"
#include "scc/model/ConditionExpression.h"
#include "scc/runtime/Condition.h"
#include "scc/runtime/observers/LocalConditionHandler.h"
#include "scc/sim/units/SimSession.h"

namespace scc::sim {
namespace {

struct OrCondition {
  std::unique_ptr<SimSession> session;
  std::atomic<int> fired{0};
  std::uint64_t id = 0;

  OrCondition() {
    auto scene = Scene::load(test::robotsDir() + "/youbot-table.scene.json");
    if (!scene) throw std::runtime_error(scene.error().message);
    auto s = SimSession::open(*scene, Simulation::kMaxSpeed);
    if (!s) throw std::runtime_error(s.error().message);
    session = std::move(*s);
    using runtime::Literal;
    const runtime::Term term =
        Literal("KinematicUnitObserver", "jointangles", "arm_joint_1", "larger", {0.7}) ||
        Literal("ObjectMemoryObserver", "cube", "y", "smaller", {-100.0});
    auto parsed = model::parseConditionTerm(term.expression());
    if (!parsed) throw std::runtime_error(parsed.error().message);
    std::string error;
    id = session->conditions().install(
        runtime::ConditionSpec{0, term.expression(), std::move(*parsed)}, {"Test"},
        [this] { ++fired; }, error);
    if (id == 0) throw std::runtime_error(error);
  }
  ~OrCondition() { session->conditions().remove(id); }

  // Events are fired from the handler's own thread: give it time to deliver.
  int firedAfterDelivery() {
    for (int i = 0; i < 200; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return fired.load();
  }
  void turnJoint() {
    session->world().setJointTargets({{"arm_joint_1", 1.0f}});
    session->world().step(1500);
  }
  // To the right on the table, away from the arm, which turns to the left (+y).
  void pushCube() {
    session->world().setObjectPose("cube", test::at(390, -200, 125));
    session->world().step(500);
  }
  void liftCube() {  // it falls back onto the table within ~0.3 s, at y = 0
    session->world().setObjectPose("cube", test::at(390, 0, 450));
    session->world().step(20);
  }
};

TEST(ConditionOr, FiresOnceWhenTheJointLiteralBecomesTrueFirst) {
  OrCondition c;
  c.session->world().step(500);
  EXPECT_EQ(c.firedAfterDelivery(), 0) << "both literals false";
  EXPECT_EQ(c.session->conditions().messages(), 0U) << "no truth changed, so nothing travels";
  c.turnJoint();
  EXPECT_EQ(c.firedAfterDelivery(), 1);
  EXPECT_EQ(c.session->conditions().messages(), 1U) << "one literal changed once";
  c.pushCube();
  EXPECT_EQ(c.firedAfterDelivery(), 1) << "the term stayed true: no second event";
  EXPECT_EQ(c.session->conditions().messages(), 2U) << "the cube literal changed once";
  EXPECT_LT(c.session->world().snapshot().objectPose("cube")->coeff(1, 3), -150.0f);
}

TEST(ConditionOr, FiresOnceWhenTheObjectLiteralBecomesTrueFirst) {
  OrCondition c;
  c.pushCube();
  EXPECT_EQ(c.firedAfterDelivery(), 1) << "the other observer's literal alone fires it";
  c.turnJoint();
  EXPECT_EQ(c.firedAfterDelivery(), 1);
  const auto history = c.session->conditions().history();
  ASSERT_EQ(history.size(), 1U);
  EXPECT_EQ(history[0].state, "Test");
  EXPECT_GE(history[0].firedAt, 0.0) << "the history knows when it fired";
  EXPECT_NE(history[0].expression.find(") || ("), std::string::npos) << history[0].expression;
}

TEST(ConditionOr, AFlickeringLiteralUnderATrueTermFiresNothingMore) {
  OrCondition c;
  c.turnJoint();
  EXPECT_EQ(c.firedAfterDelivery(), 1);
  c.pushCube();
  c.liftCube();  // back to y = 0: the cube literal goes false; the joint keeps the term true
  c.session->world().step(1000);
  c.pushCube();
  EXPECT_EQ(c.firedAfterDelivery(), 1);
  EXPECT_EQ(c.session->conditions().messages(), 4U) << "joint true; cube true, false, true";
}

TEST(ConditionOr, RemovedConditionsFireNothingAndLeaveNoLiterals) {
  OrCondition c;
  c.session->conditions().remove(c.id);
  EXPECT_EQ(c.session->conditions().active(), 0U);
  EXPECT_EQ(c.session->conditions().observer("KinematicUnitObserver")->installedCount(), 0U);
  EXPECT_EQ(c.session->conditions().observer("ObjectMemoryObserver")->installedCount(), 0U);
  c.turnJoint();
  c.pushCube();
  EXPECT_EQ(c.firedAfterDelivery(), 0);
  EXPECT_GE(c.session->conditions().history().at(0).removedAt, 0.0);
}

}  // namespace
}  // namespace scc::sim

// run() results after leaving are ignored; exceptions become Failure; Failure propagates;
// parameters do not leak between visits; missing inputs and type mismatches fail the state.
#include <thread>

#include "RuntimeHarness.h"
#include "scc/runtime/UserState.h"

namespace scc {
namespace {

using runtime::RunResult;
using runtime::Value;

class SlowWorker : public runtime::UserState {
  void run() override {
    // Ignores its 20 ms timeout and finishes late: what it produces must not reach the parent.
    // The timeout starts here, not on entering: a pool thread that starts late (TSan, load)
    // skips the run() of a visit that is already over, and then nothing would finish late.
    setTimeoutEvent(20, "TooSlow");
    while (!isRunningTaskStopped())
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    setOutput("result", 99);
    sendEvent("Finished");
  }
};

class Thrower : public runtime::UserState {
  void onEnter() override {
    where_ = getInput<std::string>("where");
    if (where_ == "onEnter") throw std::runtime_error("boom in onEnter");
    if (where_ == "none") sendEvent("Ok");
  }
  void run() override {
    if (where_ == "run") throw std::runtime_error("boom in run");
  }
  std::string where_;
};

class Visitor : public runtime::UserState {
  void onEnter() override {
    if (isLocalParameterSet("seen") || isOutputParameterSet("leaked")) {
      setOutput("leaked", true);
      sendEvent("Enough");
      return;
    }
    setLocal("seen", 1);
    int round = getInput<int>("round") + 1;
    setOutput("round", round);
    if (round < 5) {
      sendEvent("Again");
    } else {
      setOutput("leaked", false);
      sendEvent("Enough");
    }
  }
};

class Producer : public runtime::UserState {
 public:
  void onEnter() override {
    sendEvent("Produced", {{"carried", Value(std::string("not a number"))}});
  }
};

class NeedsInput : public runtime::UserState {
  void onEnter() override { sendEvent("Ok"); }
};

class Lifecycle : public ::testing::Test {
 protected:
  Lifecycle() {
    h.registry.add<SlowWorker>("LifecycleGroup", "SlowWorker");
    h.registry.add<Thrower>("LifecycleGroup", "Thrower");
    h.registry.add<Visitor>("LifecycleGroup", "Visitor");
    h.registry.add<NeedsInput>("LifecycleGroup", "NeedsInput");
    h.registry.add<Producer>("MappingGroup", "Producer");
  }
  test::RuntimeHarness h{{test::runtimeData("RuntimeTests")}};
};

TEST_F(Lifecycle, RunResultsAfterLeavingAreIgnored) {
  auto chartOwner = std::make_unique<runtime::Statechart>(h.program("LifecycleGroup", "SlowTop"));
  runtime::Statechart& chart = *chartOwner;
  chart.start({});
  RunResult r = chart.wait(std::chrono::seconds(10));
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Late");
  EXPECT_EQ(test::output(r, "result"), nullptr) << "the late output must not be mapped";
  ASSERT_TRUE(chart.pool().waitIdle(std::chrono::seconds(5)));
  EXPECT_GE(chart.eventsDropped(), 1U) << "the late Finished event is dropped";
}

TEST_F(Lifecycle, ExceptionInOnEnterBecomesFailure) {
  RunResult r = h.run("LifecycleGroup", "CatchTop", {{"where", Value(std::string("onEnter"))}});
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Failed");
}

TEST_F(Lifecycle, ExceptionInRunBecomesFailure) {
  RunResult r = h.run("LifecycleGroup", "CatchTop", {{"where", Value(std::string("run"))}});
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Failed");
}

TEST_F(Lifecycle, NoExceptionTakesTheNormalWay) {
  RunResult r = h.run("LifecycleGroup", "CatchTop", {{"where", Value(std::string("none"))}});
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Success");
}

TEST_F(Lifecycle, UnhandledFailurePropagatesToTheTopAndFailsTheRun) {
  RunResult r = h.run("LifecycleGroup", "UncaughtTop", {{"where", Value(std::string("onEnter"))}});
  EXPECT_EQ(r.outcome, RunResult::Outcome::Failed);
  EXPECT_NE(r.reason.find("UncaughtTop/Risky"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("boom in onEnter"), std::string::npos) << r.reason;
}

// A composite skill whose substep failed ends in its own Failure end state; the run's reason
// names every level and the substep's own reason.
TEST_F(Lifecycle, AFailureHandledByAFailureEndStateKeepsItsReason) {
  RunResult r = h.run("LifecycleGroup", "SkillTop");
  EXPECT_EQ(r.outcome, RunResult::Outcome::Failed);
  EXPECT_EQ(r.endState, "Failure");
  EXPECT_NE(r.reason.find("'SkillTop' reached its end state 'Failure' after: 'SkillTop/Skill' "
                          "reached its end state 'Failure' after: state 'SkillTop/Skill/Risky' "
                          "onEnter: boom in onEnter"),
            std::string::npos)
      << r.reason;
}

TEST_F(Lifecycle, ParametersDoNotLeakBetweenVisits) {
  RunResult r = h.run("LifecycleGroup", "LeakTop");
  ASSERT_TRUE(r.ok()) << r.reason;
  const Value* leaked = test::output(r, "leaked");
  ASSERT_NE(leaked, nullptr);
  EXPECT_FALSE(*leaked->get<bool>()) << "a local or output of the previous visit was still set";
}

TEST_F(Lifecycle, MissingRequiredInputFailsNamingStateAndParameter) {
  RunResult r = h.run("LifecycleGroup", "MissingTop");
  EXPECT_EQ(r.outcome, RunResult::Outcome::Failed);
  EXPECT_NE(r.reason.find("'MissingTop/Needy'"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("required input 'required'"), std::string::npos) << r.reason;
}

TEST_F(Lifecycle, TypeMismatchAtRunTimeFailsNamingTheParameter) {
  RunResult r = h.run("LifecycleGroup", "TypedTop");
  EXPECT_EQ(r.outcome, RunResult::Outcome::Failed);
  EXPECT_NE(r.reason.find("'required'"), std::string::npos) << r.reason;
  EXPECT_NE(r.reason.find("string"), std::string::npos) << r.reason;
}

TEST_F(Lifecycle, GivenInputsSatisfyRequiredOnes) {
  RunResult r = h.run("LifecycleGroup", "MissingTop", {{"given", Value(std::int32_t{3})}});
  EXPECT_TRUE(r.ok()) << r.reason;
}

}  // namespace
}  // namespace scc

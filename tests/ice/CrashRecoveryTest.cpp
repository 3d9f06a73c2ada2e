// Crash recovery over Ice with real offerer processes (scc-run(1), PROCESS MODEL): a kill -9 of
// an offerer while one of its states is active is a Failure in the parent, the launcher restarts
// it and later entries work; a caller that dies has its visits broken in the offerer (onBreak
// runs there).
#include <fstream>
#include <iostream>
#include <sstream>

#include "../runtime/RuntimeHarness.h"
#include "OfferersFixture.h"
#include "scc/runtime/Trace.h"

namespace scc {
namespace {

using runtime::RunResult;
using runtime::Value;
using namespace std::chrono_literals;

bool exists(const std::string& path) {
  return std::filesystem::exists(path);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

RunResult runEcho(test::RuntimeHarness& h, test::OfferersFixture& f, int n) {
  auto chart = std::make_unique<runtime::Statechart>(h.program("IceMainGroup", "EchoTop"));
  chart->setRemoteStates(f.remote.get());
  chart->start({{"n", Value(std::int32_t{n})}});
  return chart->wait(20s);
}

TEST(IceRemoteStates, EndStateAndOutputsCrossTheWire) {
  test::OfferersFixture f({"IceRemoteGroup"});
  test::RuntimeHarness h{{test::iceData()}};
  RunResult r = runEcho(h, f, 21);
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Success");
  ASSERT_NE(test::output(r, "result"), nullptr);
  EXPECT_EQ(*test::output(r, "result")->get<std::int32_t>(), 42);
}

TEST(IceCrashRecovery, KillNineOfTheOffererIsAFailureInTheParentAndItIsRestarted) {
  test::TempDir tmp;
  test::OfferersFixture f({"IceRemoteGroup"});
  test::RuntimeHarness h{{test::iceData()}};
  auto program = h.program("IceMainGroup", "HoldOrRecover");
  auto trace = std::make_unique<runtime::Trace>(tmp.file("trace.jsonl"), *program);
  auto chart = std::make_unique<runtime::Statechart>(program);
  chart->setRemoteStates(f.remote.get());
  chart->setTrace(trace.get());
  const std::string marker = tmp.file("hold");
  chart->start({{"marker", Value(marker)}});
  ASSERT_TRUE(test::eventually([&] { return exists(marker + ".entered"); }))
      << "Hold was not entered in the offerer";

  // Killed once the offerer has answered the entry: an unanswered entry would be sent again
  // to the restarted offerer (IceRemoteStates::sendAgain) instead of failing.
  std::this_thread::sleep_for(20ms);
  pid_t old = f.killNine("IceRemoteGroup");
  auto killed = std::chrono::steady_clock::now();
  RunResult r = chart->wait(20s);
  auto latency =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - killed).count();
  ASSERT_TRUE(r.ok()) << r.reason;
  EXPECT_EQ(r.endState, "Recovered") << "the parent's Failure transition was taken";
  chart.reset();
  trace.reset();
  EXPECT_NE(slurp(tmp.file("trace.jsonl")).find("the offerer of group 'IceRemoteGroup' died"),
            std::string::npos)
      << "the Failure names the group whose offerer died";
  EXPECT_FALSE(exists(marker + ".broken")) << "a killed process runs no onBreak";
  // The goal (under 50 ms) is measured by bench/remote; here only that it is not a time-out.
  std::cout << "kill -9 -> Failure in the parent: " << latency << " ms\n";
  EXPECT_LT(latency, 1000.0);

  // An entry right after the crash waits for the restarted offerer instead of failing.
  RunResult again = runEcho(h, f, 5);
  ASSERT_TRUE(again.ok()) << again.reason;
  EXPECT_EQ(again.endState, "Success");
  EXPECT_EQ(*test::output(again, "result")->get<std::int32_t>(), 10);
  EXPECT_EQ(f.launcher->restarts(), 1);
  pid_t now = f.launcher->pidOf("IceRemoteGroup");
  EXPECT_GT(now, 0);
  EXPECT_NE(now, old);
  EXPECT_NE(kill(old, 0), 0) << "the killed offerer was reaped";

  // And the restarted one survives a second crash the same way.
  f.killNine("IceRemoteGroup");
  ASSERT_TRUE(test::eventually([&] { return f.launcher->restarts() == 2; }));
  RunResult third = runEcho(h, f, 7);
  ASSERT_TRUE(third.ok()) << third.reason;
  EXPECT_EQ(*test::output(third, "result")->get<std::int32_t>(), 14);
}

TEST(IceCrashRecovery, ACallerThatDiesHasItsVisitsBrokenInTheOfferer) {
  test::TempDir tmp;
  // The test enters CallHold in IceCallerGroup's offerer, which enters Hold in IceRemoteGroup's:
  // the caller of Hold is then a process of its own that the test can kill.
  test::OfferersFixture f({"IceRemoteGroup", "IceCallerGroup"});
  const std::string marker = tmp.file("hold");
  std::mutex m;
  std::string event, reason;
  f.remote->enter(
      "IceCallerGroup", "CallHold", {{"marker", Value(marker)}},
      [&](const std::string& e, runtime::RemoteStates::Parameters, const std::string& why) {
        std::lock_guard lock(m);
        event = e;
        reason = why;
      });
  ASSERT_TRUE(test::eventually([&] { return exists(marker + ".entered"); }))
      << "Hold was not entered";
  std::this_thread::sleep_for(20ms);  // as above: CallHold's entry has been answered
  pid_t callee = f.launcher->pidOf("IceRemoteGroup");
  f.killNine("IceCallerGroup");
  EXPECT_TRUE(test::eventually([&] { return exists(marker + ".broken"); }, 5s))
      << "Hold's onBreak did not run in its offerer after its caller died";
  ASSERT_TRUE(test::eventually([&] {
    std::lock_guard lock(m);
    return !event.empty();
  }));
  {
    std::lock_guard lock(m);
    EXPECT_EQ(event, "Failure");
    EXPECT_NE(reason.find("the offerer of group 'IceCallerGroup' died"), std::string::npos)
        << reason;
  }
  EXPECT_EQ(f.launcher->pidOf("IceRemoteGroup"), callee) << "the callee's offerer lives on";
  EXPECT_EQ(f.remote->openVisits(), 0U);
}

}  // namespace
}  // namespace scc

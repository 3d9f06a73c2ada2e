// End to end: `scc run --scene ... --sim-offerers` simulates the YouBot and serves its
// components over Ice; the top state enters a remote state of IceSimHandGroup, which runs in
// its own scc-offerer process and uses the HandUnit and the KinematicUnitObserver's datafield
// over Ice. The test sees the hand open and close (the datafields it read) and compares them
// with the simulation's own report of the finger at the end; the state's process is not the
// simulation's.
#include <gmock/gmock.h>
#include <sys/wait.h>

#include <regex>

#include "OfferersFixture.h"
#include "SccRunProcess.h"

namespace scc {
namespace {

using namespace std::chrono_literals;
using ::testing::HasSubstr;

// The number after `prefix` in `text` ("output closed = 0.02"), or NaN.
double numberAfter(const std::string& text, const std::string& prefix) {
  std::size_t at = text.find(prefix);
  if (at == std::string::npos) return std::nan("");
  return std::stod(text.substr(at + prefix.size()));
}

// Runs the chart `state` with the simulation in scc run; returns its exit status and log.
std::pair<int, std::string> runHandOverIce(const std::vector<std::string>& extra,
                                           const std::string& state = "HandOverIce") {
  test::TempDir tmp;
  const std::string log = tmp.file("run.log");
  const std::string group =
      (test::iceData() / "source/IceTests/statecharts/IceSimMainGroup/IceSimMainGroup.scgxml")
          .string();
  std::vector<std::string> args = {
      "--no-default-package-path",
      "--plugin",
      SCC_ICE_TEST_PLUGIN,
      "--scene",
      std::string(SCC_EXAMPLES_DIR) + "/robots/youbot-table.scene.json",
      "--sim-speed",
      "max",
      "--timeout-ms",
      "60000"};
  if (state != "TimeoutOverIce")  // the states of the YouBot's gripper
    args.insert(args.end(), {"-i", "hand=\"Gripper\"", "-i", "finger=\"gripper_finger_joint_l\""});
  args.insert(args.end(), extra.begin(), extra.end());
  args.insert(args.end(), {group, state});
  pid_t pid = test::spawnSccRun(args, log);
  if (pid <= 0) return {-1, "cannot spawn scc"};
  int status = 0;
  if (!test::eventually([&] { return waitpid(pid, &status, WNOHANG) == pid; }, 90s)) {
    kill(pid, SIGKILL);
    waitpid(pid, &status, 0);
    return {-1, "scc run did not end:\n" + test::slurp(log)};
  }
  std::string text = test::slurp(log);
  text += "\nscc-run-pid " + std::to_string(pid) + "\n";
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, text};
}

TEST(SimOverIce, AnOffererGroupUsesTheHandAndAnObserverOfASimulationInAnotherProcess) {
  auto [status, log] = runHandOverIce({"--sim-offerers"});
  ASSERT_EQ(status, 0) << log;
  EXPECT_THAT(log, HasSubstr("end state: Success"));
  EXPECT_THAT(log, HasSubstr("sim: components over Ice: "));
  EXPECT_THAT(log, HasSubstr("handUnit (HandUnit)"));
  EXPECT_THAT(log, HasSubstr("kinematicUnitObserver (KinematicUnitObserver)"));
  const double opened = numberAfter(log, "output opened = ");
  const double closed = numberAfter(log, "output closed = ");
  const double reported = numberAfter(log, "sim: joint gripper_finger_joint_l = ");
  EXPECT_NEAR(opened, 30.0, 1.0) << "the datafield read over Ice after open (mm)\n" << log;
  // The simulation's own view of the finger at the end is what the group read over Ice once the
  // hand had settled: within the world's settling rule (0.5 mm from the target, or stalled) and
  // the observer's 10-step update period, against the 30 mm of the open hand.
  EXPECT_NEAR(closed, reported, 1.5) << log;
  EXPECT_LT(closed, 1.5) << log;
  // The state ran in an offerer, not in the process that has the simulation.
  const double statePid = numberAfter(log, "output pid = ");
  const double runPid = numberAfter(log, "scc-run-pid ");
  EXPECT_GT(statePid, 0) << log;
  EXPECT_NE(statePid, runPid) << log;
}

// A state in an offerer installs a condition on the simulation's KinematicUnitObserver (over
// Ice: the handler is in scc run) and ends only by its event: the finger crossed 20 mm while
// the hand opened. Before conditions travelled, installing failed the state ("no observers run").
TEST(SimOverIce, AnOffererStateWaitsForAConditionOnTheSimulationsObserver) {
  auto [status, log] =
      runHandOverIce({"--sim-offerers", "-i", "openedAbove=20.0"}, "ConditionOverIce");
  ASSERT_EQ(status, 0) << log;
  EXPECT_THAT(log, HasSubstr("end state: Success"));
  EXPECT_THAT(log, HasSubstr("conditionHandler (ConditionHandler)"));
  const double before = numberAfter(log, "output before = ");
  const double atEvent = numberAfter(log, "output atEvent = ");
  EXPECT_LT(before, 20.0) << "the finger was open before the condition was installed\n" << log;
  // The event fired once the observer saw the finger past 20 mm: read right after, it is past
  // that, and not yet all the way (30 mm) unless the hand was quicker than the event.
  EXPECT_GT(atEvent, 20.0) << log;
  EXPECT_LE(atEvent, 31.0) << log;
  EXPECT_NE(numberAfter(log, "output pid = "), numberAfter(log, "scc-run-pid ")) << log;
}

// An offerer's timeout runs on the simulation's time, which scc run shares with it: the state's
// own clock readings are simulated seconds (at most the simulation's time at the end; wall
// time, the steady clock's, would be far off), and its 3000 ms timeout spans 3 simulated s.
TEST(SimOverIce, AnOfferersTimeoutRunsOnTheSimulatedTime) {
  auto [status, log] =
      runHandOverIce({"--sim-offerers", "-i", "durationMs=3000"}, "TimeoutOverIce");
  ASSERT_EQ(status, 0) << log;
  EXPECT_THAT(log, HasSubstr("end state: Success"));
  const double enteredAt = numberAfter(log, "output enteredAt = ");
  const double leftAt = numberAfter(log, "output leftAt = ");
  const double simEnd = numberAfter(log, "sim: time ");
  EXPECT_GE(leftAt - enteredAt, 3.0) << log;
  // Its timer polls the clock on wall time, so at --sim-speed max on a busy machine it fires
  // some simulated time late (0.06 s on a quiet one); a wall-time timer let 250 s pass.
  EXPECT_LT(leftAt - enteredAt, 10.0) << log;
  EXPECT_GE(enteredAt, 0.0) << log;
  EXPECT_LE(leftAt, simEnd) << "the offerer's clock is not the simulation's\n" << log;
}

// Without --sim-offerers the group runs next to the simulation, in scc run (the default for a
// simulated robot): the same chart, the same result, one process.
TEST(SimOverIce, WithoutTheFlagTheGroupRunsInTheSimulationsProcess) {
  auto [status, log] = runHandOverIce({});
  ASSERT_EQ(status, 0) << log;
  EXPECT_THAT(log, HasSubstr("end state: Success"));
  EXPECT_EQ(log.find("components over Ice"), std::string::npos) << log;
  EXPECT_EQ(numberAfter(log, "output pid = "), numberAfter(log, "scc-run-pid ")) << log;
}

TEST(SimOverIce, SimOfferersWithoutASimulatedRobotIsAUsageError) {
  test::TempDir tmp;
  const std::string log = tmp.file("run.log");
  const std::string group =
      (test::iceData() / "source/IceTests/statecharts/IceSimMainGroup/IceSimMainGroup.scgxml")
          .string();
  pid_t pid = test::spawnSccRun({"--no-default-package-path", "--plugin", SCC_ICE_TEST_PLUGIN,
                                 "--sim-offerers", group, "HandOverIce"},
                                log);
  ASSERT_GT(pid, 0);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 2) << test::slurp(log);
  EXPECT_THAT(test::slurp(log),
              HasSubstr("--sim-offerers needs a simulated robot (--scene or --robot)"));
}

}  // namespace
}  // namespace scc

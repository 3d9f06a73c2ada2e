// Component dependencies (paper 3.3.6, 5.1) with a real scc-offerer: a group whose
// StatechartContext names a component (its Proxy RobotAPIInterfaces.kinematicUnit) is not
// offered until that component answers; when the component goes away the group is told (its
// offerer says so, and new entries wait), and when it is back the group resumes. The component
// is a KinematicUnit served over Ice by this test, registered with the locator as the
// well-known object "kinematicUnit" (the name the group's configuration would otherwise give).
#include <fcntl.h>
#include <gmock/gmock.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <fstream>
#include <future>
#include <sstream>

#include "OfferersFixture.h"
#include "SccRunProcess.h"
#include "scc/runtime/components/KinematicUnit.h"
#include "scc/wire/IceComponents.h"

namespace scc {
namespace {

using namespace std::chrono_literals;
using test::slurp;
using test::spawnSccRun;
using ::testing::HasSubstr;

class FakeKinematicUnit : public components::KinematicUnit {
 public:
  std::vector<std::string> jointNames() const override { return {"shoulder", "elbow", "wrist"}; }
  void requestJoints(const std::vector<std::string>&) override {}
  void releaseJoints(const std::vector<std::string>&) override {}
  void switchControlMode(const std::map<std::string, components::ControlMode>&) override {}
  void setJointAngles(const std::map<std::string, float>&) override {}
  void setJointVelocities(const std::map<std::string, float>&) override {}
  void setJointTorques(const std::map<std::string, float>&) override {}
};

// The offerers' standard error (they inherit ours) goes to a file while this lives.
class StderrToFile {
 public:
  explicit StderrToFile(const std::string& path) : saved_(dup(2)) {
    int fd = open(path.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_APPEND, 0644);
    dup2(fd, 2);
    close(fd);
  }
  ~StderrToFile() {
    dup2(saved_, 2);
    close(saved_);
  }
  StderrToFile(const StderrToFile&) = delete;
  StderrToFile& operator=(const StderrToFile&) = delete;

 private:
  int saved_;
};

// The component's process, as far as the offerer can tell: an adapter of its own on an
// ephemeral port, registered with the locator; destroying it is the component going away.
class ComponentServer {
 public:
  ComponentServer(const std::shared_ptr<Ice::Communicator>& communicator,
                  wire::LocalLocator& locator) {
    adapter_ = communicator->createObjectAdapterWithEndpoints("", "tcp -h 127.0.0.1 -p 0");
    auto prx = adapter_->add(wire::makeKinematicUnitServant(std::make_shared<FakeKinematicUnit>()),
                             Ice::stringToIdentity("kinematicUnit"));
    adapter_->activate();
    locator.addObject(prx);
  }
  ~ComponentServer() { adapter_->destroy(); }
  ComponentServer(const ComponentServer&) = delete;
  ComponentServer& operator=(const ComponentServer&) = delete;

 private:
  std::shared_ptr<Ice::ObjectAdapter> adapter_;
};

struct Entry {
  std::promise<std::pair<std::string, int>> promise;  // end event, joints
  std::future<std::pair<std::string, int>> future = promise.get_future();
};

std::shared_ptr<Entry> enterCountJoints(wire::IceRemoteStates& remote) {
  auto entry = std::make_shared<Entry>();
  remote.enter(
      "IceComponentGroup", "CountJoints", {},
      [entry](const std::string& event, runtime::RemoteStates::Parameters outputs,
              const std::string& reason) {
        int joints = -1;
        for (const auto& [name, value] : outputs) {
          if (name == "joints" && value.get<std::int32_t>()) joints = *value.get<std::int32_t>();
        }
        entry->promise.set_value({event == "Failure" ? "Failure: " + reason : event, joints});
      });
  return entry;
}

TEST(IceComponents, GroupStartsWhenItsComponentIsUpWaitsWhileItIsGoneAndResumes) {
  test::TempDir tmp;
  const std::string log = tmp.file("offerer.log");
  StderrToFile redirect(log);
  auto communicator = wire::makeCommunicator();
  Ice::CommunicatorHolder holder(communicator);  // destroyed last
  auto locator = std::make_unique<wire::LocalLocator>(communicator);
  communicator->setDefaultLocator(
      Ice::uncheckedCast<Ice::LocatorPrx>(communicator->stringToProxy(locator->proxy())));
  wire::OffererLauncher launcher(
      communicator, *locator,
      {SCC_OFFERER, "--no-default-package-path", "--package-path", test::iceData().string(),
       "--plugin", SCC_ICE_TEST_PLUGIN, "--component-timeout-ms", "60000",
       "--Ice.Default.Locator=" + locator->proxy()});

  // No component yet: the group's states are not offered.
  std::string error;
  EXPECT_FALSE(launcher.start("IceComponentGroup", 1500ms, error));
  EXPECT_THAT(error, HasSubstr("was not reachable"));
  ASSERT_GT(launcher.pidOf("IceComponentGroup"), 0) << "the offerer gave up instead of waiting";

  // The component starts: the offerer offers the group, and its state uses the component.
  auto component = std::make_unique<ComponentServer>(communicator, *locator);
  auto offerer = communicator->stringToProxy(wire::offererProxy("IceComponentGroup"));
  ASSERT_TRUE(test::eventually(
      [&] {
        try {
          offerer->ice_ping();
          return true;
        } catch (const Ice::Exception&) {
          return false;
        }
      },
      10s))
      << slurp(log);
  wire::IceRemoteStates remote(communicator, {"IceComponentGroup"});
  auto first = enterCountJoints(remote);
  ASSERT_EQ(first->future.wait_for(10s), std::future_status::ready);
  EXPECT_EQ(first->future.get(), std::make_pair(std::string("Done"), 3));

  // The component goes away: the group is told, and a new entry waits.
  component.reset();
  ASSERT_TRUE(test::eventually(
      [&] { return slurp(log).find("a component went away") != std::string::npos; }, 10s))
      << slurp(log);
  EXPECT_THAT(slurp(log),
              HasSubstr("group 'IceComponentGroup': a component went away; new entries wait: "
                        "RobotAPIInterfaces.kinematicUnit (kinematicUnit)"));
  auto waiting = enterCountJoints(remote);
  EXPECT_EQ(waiting->future.wait_for(800ms), std::future_status::timeout)
      << "the entry ran without its component";

  // It is back (a new process: another port): the group resumes, and the waiting entry runs.
  component = std::make_unique<ComponentServer>(communicator, *locator);
  ASSERT_EQ(waiting->future.wait_for(10s), std::future_status::ready) << slurp(log);
  EXPECT_EQ(waiting->future.get(), std::make_pair(std::string("Done"), 3));
  // The offerer logs after it resumed, so the entry can finish before the line is written.
  EXPECT_TRUE(test::eventually(
      [&] {
        return slurp(log).find("group 'IceComponentGroup': its components are back; resuming") !=
               std::string::npos;
      },
      10s))
      << slurp(log);

  pid_t pid = launcher.pidOf("IceComponentGroup");
  launcher.stopAll();
  EXPECT_NE(kill(pid, 0), 0) << "offerer " << pid << " is still there";
  EXPECT_EQ(launcher.restarts(), 0) << slurp(log);
}

// The top state's group runs in scc run itself: it too starts only once the components its
// Proxies name answer through the locator (here the test's own, as IceGrid's would be).
TEST(IceComponents, SccRunStartsTheTopGroupOnlyOnceItsComponentsAnswer) {
  test::TempDir tmp;
  const std::string log = tmp.file("run.log");
  auto communicator = wire::makeCommunicator();
  Ice::CommunicatorHolder holder(communicator);
  auto locator = std::make_unique<wire::LocalLocator>(communicator);
  const std::string group =
      (test::iceData() / "source/IceTests/statecharts/IceComponentGroup/IceComponentGroup.scgxml")
          .string();
  pid_t pid = spawnSccRun({"--no-default-package-path", "--plugin", SCC_ICE_TEST_PLUGIN,
                           "--locator", locator->proxy(), group, "CountJoints"},
                          log);
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(test::eventually(
      [&] { return slurp(log).find("waiting for its components") != std::string::npos; }, 20s))
      << slurp(log);
  std::this_thread::sleep_for(1s);
  int status = 0;
  ASSERT_EQ(waitpid(pid, &status, WNOHANG), 0) << "scc run did not wait:\n" << slurp(log);
  EXPECT_EQ(slurp(log).find("end state"), std::string::npos)
      << "the state ran without its component";

  auto component = std::make_unique<ComponentServer>(communicator, *locator);
  pid_t done = 0;
  ASSERT_TRUE(test::eventually(
      [&] {
        done = waitpid(pid, &status, WNOHANG);
        return done == pid;
      },
      30s))
      << slurp(log);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << slurp(log);
  EXPECT_THAT(slurp(log), HasSubstr("end state: Done"));
  EXPECT_THAT(slurp(log), HasSubstr("output joints = 3"));
}

// scc run of IceComponentGroup's CountJoints against `locator`, which serves no component yet.
pid_t spawnCountJoints(wire::LocalLocator& locator, const std::string& componentTimeoutMs,
                       const std::string& log) {
  const std::string group =
      (test::iceData() / "source/IceTests/statecharts/IceComponentGroup/IceComponentGroup.scgxml")
          .string();
  return spawnSccRun(
      {"--no-default-package-path", "--plugin", SCC_ICE_TEST_PLUGIN, "--locator", locator.proxy(),
       "--component-timeout-ms", componentTimeoutMs, group, "CountJoints"},
      log);
}

// Ctrl-C while scc run waits for the components ends it at once, naming what it waited for
// (before, the signal was ignored until the wait gave up).
TEST(IceComponents, SccRunStopsAtOnceWhileWaitingForComponents) {
  test::TempDir tmp;
  const std::string log = tmp.file("run.log");
  auto communicator = wire::makeCommunicator();
  Ice::CommunicatorHolder holder(communicator);
  auto locator = std::make_unique<wire::LocalLocator>(communicator);
  pid_t pid = spawnCountJoints(*locator, "60000", log);
  ASSERT_GT(pid, 0);
  test::StopsAtEnd stop(pid);
  ASSERT_TRUE(test::eventually(
      [&] { return slurp(log).find("waiting for its components") != std::string::npos; }, 20s))
      << slurp(log);
  std::this_thread::sleep_for(300ms);
  auto sent = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(pid, SIGINT), 0);
  int status = 0;
  ASSERT_TRUE(test::eventually([&] { return waitpid(pid, &status, WNOHANG) == pid; }, 10s))
      << slurp(log);
  auto took = std::chrono::steady_clock::now() - sent;
  EXPECT_LT(took, 1s) << "the goal is 100 ms";
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 3) << slurp(log);
  EXPECT_THAT(slurp(log), HasSubstr("scc run: stopped by SIGINT while waiting for the components "
                                    "of group 'IceComponentGroup': "));
  EXPECT_THAT(slurp(log), HasSubstr("; no state ran"));
}

// Without the component, scc run gives up after --component-timeout-ms, naming it.
TEST(IceComponents, SccRunNamesTheComponentThatNeverAnswers) {
  test::TempDir tmp;
  const std::string log = tmp.file("run.log");
  auto communicator = wire::makeCommunicator();
  Ice::CommunicatorHolder holder(communicator);
  auto locator = std::make_unique<wire::LocalLocator>(communicator);
  pid_t pid = spawnCountJoints(*locator, "1000", log);
  ASSERT_GT(pid, 0);
  int status = 0;
  ASSERT_TRUE(test::eventually([&] { return waitpid(pid, &status, WNOHANG) == pid; }, 30s))
      << slurp(log);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 4) << slurp(log);
  EXPECT_THAT(slurp(log),
              HasSubstr("group 'IceComponentGroup': components not reachable after 1000 ms: "
                        "RobotAPIInterfaces.kinematicUnit"));
}

}  // namespace
}  // namespace scc

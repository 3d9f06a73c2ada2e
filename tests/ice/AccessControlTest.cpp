// Another local user finds scc run's locator port on an offerer's command line (/proc shows it
// to everyone) and the offerers' ports by scanning. Without the run's secret (SCC_RUN_SECRET,
// which /proc shows only to the run's own user) it can neither list, call nor re-register
// anything, and the run goes on undisturbed (before the secret, re-registering an offerer
// stalled a crash-recovery run). The test plays that user with a communicator that has no
// secret, and the run's own user (reading the run's environment) as the control that the calls
// work.
#include <gmock/gmock.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "OfferersFixture.h"
#include "SccRunProcess.h"
#include "scc/wire/RemoteStateOfferer.h"
#include "scc/wire/RunSecret.h"

namespace scc {
namespace {

using namespace std::chrono_literals;
using test::slurp;

// The NUL-separated strings of /proc/PID/<what> (cmdline, environ).
std::vector<std::string> procStrings(pid_t pid, const char* what) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/" + what, std::ios::binary);
  std::vector<std::string> out;
  std::string s;
  while (std::getline(in, s, '\0'))
    out.push_back(s);
  return out;
}

pid_t childOf(pid_t parent) {
  for (const auto& e : std::filesystem::directory_iterator("/proc")) {
    std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string line;
    std::getline(stat, line);
    std::istringstream fields(line.substr(line.rfind(')') + 2));
    std::string state;
    pid_t ppid = 0;
    fields >> state >> ppid;
    if (ppid == parent) return static_cast<pid_t>(std::stoi(name));
  }
  return -1;
}

template <typename Call>
bool refused(Call call) {
  try {
    call();
  } catch (const Ice::ObjectNotExistException&) {
    return true;
  }
  return false;
}

TEST(IceAccessControl, WithoutTheRunsSecretNothingOfTheRunCanBeListedCalledOrReRegistered) {
  ASSERT_EQ(unsetenv(wire::kRunSecretVariable), 0);  // this process is the other user
  test::TempDir tmp;
  const std::string log = tmp.file("run.log");
  const std::string marker = tmp.file("hold");
  const std::string group =
      (test::iceData() / "source/IceTests/statecharts/IceMainGroup/IceMainGroup.scgxml").string();
  pid_t run = test::spawnSccRun(
      {"--no-default-package-path", "-P", test::iceData().string(), "--plugin", SCC_ICE_TEST_PLUGIN,
       group, "HoldOrRecover", "-i", "marker=\"" + marker + "\""},
      log);
  ASSERT_GT(run, 0);
  test::StopsAtEnd stop(run);
  ASSERT_TRUE(test::eventually([&] { return std::filesystem::exists(marker + ".entered"); }, 20s))
      << slurp(log);

  // What everyone sees: the locator on the offerer's command line.
  pid_t offerer = childOf(run);
  ASSERT_GT(offerer, 0);
  std::string locatorProxy;
  for (const std::string& arg : procStrings(offerer, "cmdline")) {
    if (arg.rfind("--Ice.Default.Locator=", 0) == 0) locatorProxy = arg.substr(22);
  }
  ASSERT_FALSE(locatorProxy.empty()) << "no locator on the offerer's command line";
  // What only the run's user sees: the secret in the environment of the processes it started
  // (/proc shows scc run's own environment as it was exec'd, before it made the secret).
  std::string secret;
  for (const std::string& var : procStrings(offerer, "environ")) {
    if (var.rfind(std::string(wire::kRunSecretVariable) + "=", 0) == 0)
      secret = var.substr(std::string(wire::kRunSecretVariable).size() + 1);
  }
  ASSERT_EQ(secret.size(), 64U) << "the offerer has no secret of 32 random bytes";

  Ice::CommunicatorHolder ice(Ice::initialize());
  auto locator = Ice::uncheckedCast<Ice::LocatorPrx>(ice->stringToProxy(locatorProxy));
  auto registry = Ice::uncheckedCast<Ice::LocatorRegistryPrx>(
      ice->stringToProxy("SccLocator/Registry")->ice_endpoints(locator->ice_getEndpoints()));
  auto objects = Ice::uncheckedCast<wire::ObjectRegistryPrx>(
      ice->stringToProxy("SccLocator/Objects")->ice_endpoints(locator->ice_getEndpoints()));
  const std::string adapter = wire::offererName("IceRemoteGroup");
  const Ice::Context withSecret{{wire::kRunSecretContextKey, secret}};

  // The control: with the secret the locator answers with the offerer's endpoints.
  auto found = locator->findAdapterById(adapter, withSecret);
  ASSERT_NE(found, nullptr);
  auto offererPrx = Ice::uncheckedCast<wire::RemoteStateOffererPrx>(
      ice->stringToProxy(adapter)->ice_endpoints(found->ice_getEndpoints()));
  EXPECT_NO_THROW(offererPrx->ping(withSecret));

  // Without it: nothing there, whatever is asked.
  EXPECT_TRUE(refused([&] { locator->ice_ping(); }));
  EXPECT_TRUE(refused([&] { locator->findAdapterById(adapter); }));
  EXPECT_TRUE(refused([&] { locator->getRegistry(); }));
  EXPECT_TRUE(refused([&] { registry->setAdapterDirectProxy(adapter, nullptr); }));
  EXPECT_TRUE(refused([&] { objects->removeObject(Ice::stringToIdentity(adapter)); }));
  EXPECT_TRUE(refused([&] { offererPrx->ping(); }));
  EXPECT_TRUE(refused([&] { offererPrx->breakVisit(1); }));
  // One character changed (a secret may itself start with '0').
  const std::string wrong = (secret[0] == '0' ? "1" : "0") + secret.substr(1);
  EXPECT_TRUE(refused([&] { offererPrx->ping({{wire::kRunSecretContextKey, wrong}}); }))
      << "a wrong secret is no secret";

  // The run was not disturbed: the offerer is still registered, and a stop breaks Hold there.
  EXPECT_NE(locator->findAdapterById(adapter, withSecret), nullptr);
  ASSERT_EQ(kill(run, SIGINT), 0);
  int status = 0;
  ASSERT_TRUE(test::eventually([&] { return waitpid(run, &status, WNOHANG) == run; }, 20s))
      << slurp(log);
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << slurp(log);
  EXPECT_TRUE(std::filesystem::exists(marker + ".broken")) << "Hold's onBreak did not run";
}

}  // namespace
}  // namespace scc

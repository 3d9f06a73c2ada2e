// Another local user finds scc run's locator port on an offerer's command line (/proc shows it
// to everyone) and the offerers' ports by scanning. Without the run's secret (SCC_RUN_SECRET,
// which /proc shows only to the run's own user) it can neither list, call nor re-register
// anything, and the run goes on undisturbed (before the secret, re-registering an offerer
// stalled a crash-recovery run). The test plays that user with a communicator that has no
// secret, and the run's own user (reading the run's environment) as the control that the calls
// work. A process of the run's own user that breaks the protocol is refused, and the run goes on.
#include <gmock/gmock.h>
#include <signal.h>
#include <sys/wait.h>

#include <filesystem>
#include <fstream>
#include <optional>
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

// scc run holding IceMainGroup's HoldOrRecover (a remote Hold in IceRemoteGroup's offerer),
// and what another user sees of it (the locator on the offerer's command line) and what only
// the run's user can read (the secret in the offerer's environment).
class IceAccessControl : public ::testing::Test {
 protected:
  void SetUp() override {
    ASSERT_EQ(unsetenv(wire::kRunSecretVariable), 0);  // this process is the other user
    const std::string group =
        (test::iceData() / "source/IceTests/statecharts/IceMainGroup/IceMainGroup.scgxml").string();
    run_ = test::spawnSccRun(
        {"--no-default-package-path", "-P", test::iceData().string(), "--plugin",
         SCC_ICE_TEST_PLUGIN, group, "HoldOrRecover", "-i", "marker=\"" + marker_ + "\""},
        log_);
    ASSERT_GT(run_, 0);
    stop_.emplace(run_);
    ASSERT_TRUE(
        test::eventually([&] { return std::filesystem::exists(marker_ + ".entered"); }, 20s))
        << slurp(log_);

    pid_t offerer = childOf(run_);
    ASSERT_GT(offerer, 0);
    std::string locatorProxy;
    for (const std::string& arg : procStrings(offerer, "cmdline")) {
      if (arg.rfind("--Ice.Default.Locator=", 0) == 0) locatorProxy = arg.substr(22);
    }
    ASSERT_FALSE(locatorProxy.empty()) << "no locator on the offerer's command line";
    // /proc shows scc run's own environment as it was exec'd, before it made the secret.
    for (const std::string& var : procStrings(offerer, "environ")) {
      if (var.rfind(std::string(wire::kRunSecretVariable) + "=", 0) == 0)
        secret_ = var.substr(std::string(wire::kRunSecretVariable).size() + 1);
    }
    ASSERT_EQ(secret_.size(), 64U) << "the offerer has no secret of 32 random bytes";
    withSecret_ = {{wire::kRunSecretContextKey, secret_}};
    locator_ = Ice::uncheckedCast<Ice::LocatorPrx>(ice_->stringToProxy(locatorProxy));
    auto found = locator_->findAdapterById(adapter_, withSecret_);
    ASSERT_NE(found, nullptr);
    offerer_ = Ice::uncheckedCast<wire::RemoteStateOffererPrx>(
        ice_->stringToProxy(adapter_)->ice_endpoints(found->ice_getEndpoints()));
  }

  // The run was not disturbed: the offerer is still registered, and a stop breaks Hold there.
  void expectUndisturbed() {
    EXPECT_NE(locator_->findAdapterById(adapter_, withSecret_), nullptr);
    ASSERT_EQ(kill(run_, SIGINT), 0);
    int status = 0;
    ASSERT_TRUE(test::eventually([&] { return waitpid(run_, &status, WNOHANG) == run_; }, 20s))
        << slurp(log_);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 3) << slurp(log_);
    EXPECT_TRUE(std::filesystem::exists(marker_ + ".broken")) << "Hold's onBreak did not run";
  }

  test::TempDir tmp_;
  const std::string log_ = tmp_.file("run.log");
  const std::string marker_ = tmp_.file("hold");
  const std::string adapter_ = wire::offererName("IceRemoteGroup");
  pid_t run_ = -1;
  std::optional<test::StopsAtEnd> stop_;
  std::string secret_;
  Ice::Context withSecret_;
  Ice::CommunicatorHolder ice_{Ice::initialize()};
  std::shared_ptr<Ice::LocatorPrx> locator_;
  std::shared_ptr<wire::RemoteStateOffererPrx> offerer_;
};

TEST_F(IceAccessControl, WithoutTheRunsSecretNothingOfTheRunCanBeListedCalledOrReRegistered) {
  auto registry = Ice::uncheckedCast<Ice::LocatorRegistryPrx>(
      ice_->stringToProxy("SccLocator/Registry")->ice_endpoints(locator_->ice_getEndpoints()));
  auto objects = Ice::uncheckedCast<wire::ObjectRegistryPrx>(
      ice_->stringToProxy("SccLocator/Objects")->ice_endpoints(locator_->ice_getEndpoints()));
  // The control: with the secret the offerer answers.
  EXPECT_NO_THROW(offerer_->ping(withSecret_));

  // Without it: nothing there, whatever is asked.
  EXPECT_TRUE(refused([&] { locator_->ice_ping(); }));
  EXPECT_TRUE(refused([&] { locator_->findAdapterById(adapter_); }));
  EXPECT_TRUE(refused([&] { locator_->getRegistry(); }));
  EXPECT_TRUE(refused([&] { registry->setAdapterDirectProxy(adapter_, nullptr); }));
  EXPECT_TRUE(refused([&] { objects->removeObject(Ice::stringToIdentity(adapter_)); }));
  EXPECT_TRUE(refused([&] { offerer_->ping(); }));
  EXPECT_TRUE(refused([&] { offerer_->breakVisit(1); }));
  // One character changed (a secret may itself start with '0').
  const std::string wrong = (secret_[0] == '0' ? "1" : "0") + secret_.substr(1);
  EXPECT_TRUE(refused([&] { offerer_->ping({{wire::kRunSecretContextKey, wrong}}); }))
      << "a wrong secret is no secret";
  expectUndisturbed();
}

// Records the ends of the visits this test enters itself.
class Ends : public wire::VisitCallback {
 public:
  void finished(long long /*visit*/, std::string /*event*/, wire::Params /*outputs*/,
                std::string /*reason*/, const Ice::Current& /*current*/) override {}
  void progress(long long /*visit*/, Ice::StringSeq /*active*/,
                const Ice::Current& /*current*/) override {}
};

// A caller with the secret that breaks the protocol (found by tests/fuzz/fuzz_offerer): each
// request is refused, and the offerer serves on.
TEST_F(IceAccessControl, ACallerThatBreaksTheProtocolIsRefusedAndTheOffererServesOn) {
  auto callbacks = ice_->createObjectAdapter("");
  auto ends =
      Ice::uncheckedCast<wire::VisitCallbackPrx>(callbacks->addWithUUID(std::make_shared<Ends>()));
  callbacks->activate();
  auto hold = [&](const std::string& marker) {
    return wire::Params{{"marker", "string", "\"" + marker + "\""}};
  };

  // An enter without a callback (it crashed the offerer).
  EXPECT_THROW(offerer_->enter(1, "Hold", hold(tmp_.file("a")), nullptr, Ice::nullopt, withSecret_),
               Ice::UnknownException);
  // An echo reply over Ice.MessageSizeMax (256 MiB) is refused before it is made.
  EXPECT_THROW(offerer_->echo({}, 300 << 20, withSecret_), Ice::UnknownLocalException);
  EXPECT_EQ(offerer_->echo({}, 1000, withSecret_).size(), 1000U);

  // A caller whose first request is a break (its close used not to break its visits), that
  // then enters visit 6 twice (the second entry lost the first).
  auto caller = offerer_->ice_connectionId("breaks-first");
  caller->ice_getConnection()->setAdapter(callbacks);
  caller->breakVisit(5, withSecret_);
  const std::string first = tmp_.file("first");
  const std::string second = tmp_.file("second");
  caller->enter(6, "Hold", hold(first), ends, Ice::nullopt, withSecret_);
  ASSERT_TRUE(test::eventually([&] { return std::filesystem::exists(first + ".entered"); }, 20s))
      << slurp(log_);
  EXPECT_THROW(caller->enter(6, "Hold", hold(second), ends, Ice::nullopt, withSecret_),
               Ice::UnknownException);
  // The caller goes away: its visit is broken.
  caller->ice_getConnection()->close(Ice::ConnectionClose::Forcefully);
  EXPECT_TRUE(test::eventually([&] { return std::filesystem::exists(first + ".broken"); }, 20s))
      << "the visit of a caller that went away was not broken";
  EXPECT_FALSE(std::filesystem::exists(second + ".entered")) << "a second visit 6 was entered";
  EXPECT_NO_THROW(offerer_->ping(withSecret_));
  expectUndisturbed();
}

}  // namespace
}  // namespace scc

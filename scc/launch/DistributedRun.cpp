#include "scc/launch/DistributedRun.h"

#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <set>
#include <thread>

#include "scc/wire/IceRemoteStates.h"
#include "scc/wire/IceSetup.h"
#include "scc/wire/LocalLocator.h"
#include "scc/wire/OffererLauncher.h"

namespace scc::launch {
namespace fs = std::filesystem;

namespace {

// scc-offerer next to this scc (build tree and installation alike), unless SCC_OFFERER says.
std::string offererProgram() {
  if (const char* env = std::getenv("SCC_OFFERER"); env != nullptr && *env != '\0') return env;
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return (self.parent_path() / "scc-offerer").string();
}

class IceDistributedRun : public DistributedRun {
 public:
  IceDistributedRun(const RunOptions& options, const std::vector<std::string>& packageRoots,
                    const std::vector<std::string>& groups)
      : communicator_(wire::makeCommunicator()),
        locator_(std::make_unique<wire::LocalLocator>(communicator_)),
        groups_(groups) {
    communicator_->setDefaultLocator(
        Ice::uncheckedCast<Ice::LocatorPrx>(communicator_->stringToProxy(locator_->proxy())));
    std::vector<std::string> command{offererProgram()};
    for (const std::string& p : options.paths.packagePath)
      command.insert(command.end(), {"--package-path", p});
    for (const std::string& p : packageRoots)
      command.insert(command.end(), {"--package-path", p});
    if (options.paths.noDefaultPackagePath) command.emplace_back("--no-default-package-path");
    if (options.profile) command.insert(command.end(), {"--profile", *options.profile});
    for (const std::string& p : options.plugins)
      command.insert(command.end(), {"--plugin", p});
    for (const std::string& p : options.pluginPaths)
      command.insert(command.end(), {"--plugin-path", p});
    command.push_back("--Ice.Default.Locator=" + locator_->proxy());
    launcher_ =
        std::make_unique<wire::OffererLauncher>(communicator_, *locator_, std::move(command));
    launcher_->onRestart([](const std::string& group, const std::string& why) {
      std::cerr << "scc run: the offerer of group '" << group << "' " << why << "; restarted it\n";
    });
    remote_ = std::make_unique<wire::IceRemoteStates>(
        communicator_, std::set<std::string>(groups.begin(), groups.end()));
  }
  ~IceDistributedRun() override { stop(); }

  bool startAll(std::string& error) {
    for (const std::string& g : groups_) {
      if (!launcher_->start(g, std::chrono::seconds(20), error)) return false;
    }
    return true;
  }
  runtime::RemoteStates& remoteStates() override { return *remote_; }
  wire::LocalLocator& locator() { return *locator_; }
  void stop() override {
    if (stopped_) return;
    stopped_ = true;
    remote_.reset();  // breaks visits still open (their onBreak runs in the offerers)
    launcher_->stopAll();
    launcher_.reset();
    locator_.reset();
    communicator_->destroy();
  }

 private:
  std::shared_ptr<Ice::Communicator> communicator() const override { return communicator_; }
  std::shared_ptr<Ice::Communicator> communicator_;
  std::unique_ptr<wire::LocalLocator> locator_;
  std::unique_ptr<wire::OffererLauncher> launcher_;
  std::unique_ptr<wire::IceRemoteStates> remote_;
  std::vector<std::string> groups_;
  bool stopped_ = false;
};

// The offerers were deployed (scc deploy, IceGrid): found through the given locator, which
// also restarts them (activation "always"); nothing is started or stopped here.
class DeployedRun : public DistributedRun {
 public:
  DeployedRun(std::shared_ptr<Ice::Communicator> communicator,
              const std::vector<std::string>& groups)
      : communicator_(std::move(communicator)), groups_(groups) {
    remote_ = std::make_unique<wire::IceRemoteStates>(
        communicator_, std::set<std::string>(groups.begin(), groups.end()));
  }
  ~DeployedRun() override { stop(); }

  // Waits until every offerer answers (IceGrid may still be activating one).
  bool reachAll(std::chrono::milliseconds timeout, std::string& error) {
    auto deadline = std::chrono::steady_clock::now() + timeout;
    for (const std::string& g : groups_) {
      auto prx = communicator_->stringToProxy(wire::offererProxy(g));
      while (true) {
        try {
          prx->ice_ping();
          break;
        } catch (const Ice::Exception& e) {
          if (std::chrono::steady_clock::now() >= deadline) {
            error = "the offerer of group '" + g + "' (" + wire::offererName(g) +
                    ") does not answer through the locator '" +
                    communicator_->getProperties()->getProperty("Ice.Default.Locator") +
                    "': " + e.ice_id() +
                    " (is the descriptor of scc deploy added to the registry, and its node up?)";
            return false;
          }
          std::this_thread::sleep_for(std::chrono::milliseconds(100));
        }
      }
    }
    return true;
  }
  runtime::RemoteStates& remoteStates() override { return *remote_; }
  void stop() override {
    if (stopped_) return;
    stopped_ = true;
    remote_.reset();  // breaks visits still open (their onBreak runs in the offerers)
    communicator_->destroy();
  }

 private:
  std::shared_ptr<Ice::Communicator> communicator() const override { return communicator_; }
  std::shared_ptr<Ice::Communicator> communicator_;
  std::vector<std::string> groups_;
  std::unique_ptr<wire::IceRemoteStates> remote_;
  bool stopped_ = false;
};

std::unique_ptr<DistributedRun> startDeployed(const RunOptions& options,
                                              const std::vector<std::string>& groups,
                                              std::string& error) {
  std::shared_ptr<Ice::Communicator> communicator;
  try {
    communicator =
        wire::makeCommunicator(options.iceConfig.value_or(""), options.locator.value_or(""));
  } catch (const Ice::FileException& e) {
    error = "cannot read the Ice configuration '" + options.iceConfig.value_or("") +
            "': " + std::strerror(e.error);
    return nullptr;
  }
  std::string locator = communicator->getProperties()->getProperty("Ice.Default.Locator");
  if (locator.empty() || !communicator->getDefaultLocator()) {
    communicator->destroy();
    error = "'" + options.iceConfig.value_or("") +
            "' sets no Ice.Default.Locator; name the registry with --locator";
    return nullptr;
  }
  auto run = std::make_unique<DeployedRun>(communicator, groups);
  if (!run->reachAll(std::chrono::seconds(20), error)) return nullptr;
  return run;
}

}  // namespace

std::unique_ptr<DistributedRun> DistributedRun::start(const RunOptions& options,
                                                      const std::vector<std::string>& packageRoots,
                                                      const std::vector<std::string>& remoteGroups,
                                                      std::string& error,
                                                      const BeforeOfferers& beforeOfferers) {
  if (options.locator || options.iceConfig) {
    try {
      return startDeployed(options, remoteGroups, error);
    } catch (const Ice::ProxyParseException& e) {
      error = "the locator is not an Ice proxy: " + e.str;
      return nullptr;
    } catch (const Ice::Exception& e) {
      error = std::string("bad --locator or --ice-config: ") + e.ice_id();
      return nullptr;
    }
  }
  auto run = std::make_unique<IceDistributedRun>(options, packageRoots, remoteGroups);
  if (beforeOfferers)
    beforeOfferers(static_cast<DistributedRun&>(*run).communicator(), run->locator());
  if (!run->startAll(error)) return nullptr;  // the destructor stops those that started
  return run;
}

}  // namespace scc::launch

#pragma once
// Real scc-offerer processes for a test, started the way `scc run` starts them (a locator in
// this process, one child per group, restarted when it dies), with the test package of
// tests/ice/data and its plugin. Stopping them is by PID (the launcher's), and the destructor
// checks that none is left.
#include <gtest/gtest.h>
#include <signal.h>
#include <stdlib.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "scc/wire/IceRemoteStates.h"
#include "scc/wire/IceSetup.h"
#include "scc/wire/LocalLocator.h"
#include "scc/wire/OffererLauncher.h"

namespace scc::test {

inline std::filesystem::path iceData() {
  return std::filesystem::path(SCC_ICE_TEST_DATA) / "IceTests";
}

// Polls `done` every millisecond until it holds or `timeout` passes.
template <typename F>
bool eventually(F done, std::chrono::milliseconds timeout = std::chrono::seconds(10)) {
  auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return true;
}

// A fresh folder for the files the test states leave (Hold's markers).
class TempDir {
 public:
  TempDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "scc-ice-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    path = pattern;
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  [[nodiscard]] std::string file(const std::string& name) const { return (path / name).string(); }
  std::filesystem::path path;
};

class OfferersFixture {
 public:
  explicit OfferersFixture(const std::vector<std::string>& groups)
      : communicator(wire::makeCommunicator()),
        locator(std::make_unique<wire::LocalLocator>(communicator)) {
    communicator->setDefaultLocator(
        Ice::uncheckedCast<Ice::LocatorPrx>(communicator->stringToProxy(locator->proxy())));
    std::vector<std::string> command{SCC_OFFERER,
                                     "--no-default-package-path",
                                     "--package-path",
                                     iceData().string(),
                                     "--plugin",
                                     SCC_ICE_TEST_PLUGIN,
                                     "--Ice.Default.Locator=" + locator->proxy()};
    launcher = std::make_unique<wire::OffererLauncher>(communicator, *locator, command);
    for (const std::string& g : groups) {
      std::string error;
      if (!launcher->start(g, std::chrono::seconds(20), error)) throw std::runtime_error(error);
    }
    remote = std::make_unique<wire::IceRemoteStates>(
        communicator, std::set<std::string>(groups.begin(), groups.end()));
  }
  ~OfferersFixture() {
    remote.reset();
    std::vector<pid_t> started = everyPid;
    for (pid_t p : launcher->pids())
      started.push_back(p);
    launcher->stopAll();
    for (pid_t p : started)
      EXPECT_NE(kill(p, 0), 0) << "offerer " << p << " is still there";
    launcher.reset();
    locator.reset();
    communicator->destroy();
  }
  OfferersFixture(const OfferersFixture&) = delete;
  OfferersFixture& operator=(const OfferersFixture&) = delete;

  // kill -9 of the group's offerer; returns its PID (remembered for the final check).
  pid_t killNine(const std::string& group) {
    pid_t pid = launcher->pidOf(group);
    if (pid <= 0) throw std::runtime_error("no offerer for " + group);
    everyPid.push_back(pid);
    kill(pid, SIGKILL);
    return pid;
  }

  std::shared_ptr<Ice::Communicator> communicator;
  std::unique_ptr<wire::LocalLocator> locator;
  std::unique_ptr<wire::OffererLauncher> launcher;
  std::unique_ptr<wire::IceRemoteStates> remote;
  std::vector<pid_t> everyPid;
};

}  // namespace scc::test

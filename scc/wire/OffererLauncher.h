#pragma once
// Starts the RemoteStateOfferers a run needs as child processes (scc run's distributed mode),
// waits until each is reachable, restarts one that dies (crash recovery: later entries of its
// states work again) and stops them all at the end. Children get their own process group (a
// Ctrl-C reaches scc run, which breaks the visits first and then stops the offerers) and die
// with their parent (PR_SET_PDEATHSIG), so that not even a kill -9 of scc run leaves one behind.
#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <Ice/Ice.h>

namespace scc::wire {

class LocalLocator;

class OffererLauncher {
 public:
  // `command`: the offerer's program and the arguments every offerer gets (package path,
  // profile, plugins, locator); the launcher adds "--group <G>".
  OffererLauncher(std::shared_ptr<Ice::Communicator> communicator, LocalLocator& locator,
                  std::vector<std::string> command);
  ~OffererLauncher();  // stops every offerer
  OffererLauncher(const OffererLauncher&) = delete;
  OffererLauncher& operator=(const OffererLauncher&) = delete;

  // Starts the offerer of `group` and waits until its proxy answers; false (with `error`) if
  // it does not within `timeout` or exits first.
  bool start(const std::string& group, std::chrono::milliseconds timeout, std::string& error);
  // Stops all offerers: SIGTERM (they break their visits and exit), SIGKILL after `grace`.
  void stopAll(std::chrono::milliseconds grace = std::chrono::milliseconds(3000));
  // Called with the group and a description whenever an offerer died and was restarted.
  void onRestart(std::function<void(const std::string&, const std::string&)> f) {
    onRestart_ = std::move(f);
  }
  [[nodiscard]] int restarts() const { return restarts_.load(); }
  [[nodiscard]] std::vector<pid_t> pids() const;
  // The process that offers `group` now (-1 while it is being restarted, or unknown).
  [[nodiscard]] pid_t pidOf(const std::string& group) const;
  // SIGKILL to the process group of every offerer of every launcher in this process: for a
  // process about to _exit() before any state ran (a signal while the offerers start).
  static void killEveryOfferer();

 private:
  struct Child {
    std::string group;
    pid_t pid = -1;
    pid_t processGroup = -1;  // the last process's group (its id is that pid), swept at the end
    std::thread watcher;
  };
  pid_t spawn(const std::string& group, std::string& error);
  void watch(Child& child);
  bool waitReachable(const std::string& group, pid_t pid, std::chrono::milliseconds timeout,
                     std::string& error);

  std::shared_ptr<Ice::Communicator> communicator_;
  LocalLocator& locator_;
  std::vector<std::string> command_;
  std::function<void(const std::string&, const std::string&)> onRestart_;
  mutable std::mutex mutex_;
  std::condition_variable exited_;
  bool stopping_ = false;
  std::atomic<int> restarts_{0};
  std::vector<std::unique_ptr<Child>> children_;
};

}  // namespace scc::wire

#include "scc/wire/OffererLauncher.h"

#include <fcntl.h>
#include <linux/close_range.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <cstring>
#include <thread>

#include "scc/runtime/SharedClock.h"
#include "scc/wire/IceSetup.h"
#include "scc/wire/LocalLocator.h"

namespace scc::wire {

namespace {
// Marks every descriptor from 3 up close-on-exec in the forked child (async-signal-safe), but
// `keep` (the simulation's shared clock, whose number the offerer finds in its environment):
// the parent's trace file, the locator's listening socket and Ice's pipes must not stay open in
// an offerer that outlives the run. close_range(2) does it at once (Linux 5.11); else one fcntl
// per descriptor up to `maxFd`, known before the fork.
void closeOnExecFrom3(int maxFd, int keep) {
  if (syscall(SYS_close_range, 3U, ~0U, CLOSE_RANGE_CLOEXEC) != 0) {
    for (int fd = 3; fd < maxFd; ++fd) {
      int flags = fcntl(fd, F_GETFD);
      if (flags >= 0) fcntl(fd, F_SETFD, flags | FD_CLOEXEC);
    }
  }
  if (keep < 3) return;
  int flags = fcntl(keep, F_GETFD);
  if (flags >= 0) fcntl(keep, F_SETFD, flags & ~FD_CLOEXEC);
}

// The descriptor named by SCC_SIM_CLOCK_FD, or -1.
int sharedClockFd() {
  const char* text = std::getenv(runtime::kSharedClockEnv);
  if (text == nullptr || *text == '\0') return -1;
  char* end = nullptr;
  long fd = std::strtol(text, &end, 10);
  return *end == '\0' && fd >= 0 && fd < 65536 ? static_cast<int>(fd) : -1;
}

std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}
}  // namespace

namespace {
// The launchers alive in this process, for killEveryOfferer().
std::mutex gLaunchersMutex;
std::vector<OffererLauncher*> gLaunchers;
}  // namespace

OffererLauncher::OffererLauncher(std::shared_ptr<Ice::Communicator> communicator,
                                 LocalLocator& locator, std::vector<std::string> command)
    : communicator_(std::move(communicator)), locator_(locator), command_(std::move(command)) {
  std::lock_guard lock(gLaunchersMutex);
  gLaunchers.push_back(this);
}

OffererLauncher::~OffererLauncher() {
  {
    std::lock_guard lock(gLaunchersMutex);
    std::erase(gLaunchers, this);
  }
  stopAll();
}

void OffererLauncher::killEveryOfferer() {
  std::lock_guard lock(gLaunchersMutex);
  for (OffererLauncher* launcher : gLaunchers) {
    std::lock_guard children(launcher->mutex_);
    for (const auto& c : launcher->children_) {
      if (c->pid > 0) kill(-c->pid, SIGKILL);
      if (c->processGroup > 0 && c->processGroup != c->pid) kill(-c->processGroup, SIGKILL);
    }
  }
}

pid_t OffererLauncher::spawn(const std::string& group, std::string& error) {
  std::vector<std::string> args = command_;
  args.emplace_back("--group");
  args.push_back(group);
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t parent = getpid();
  long openMax = sysconf(_SC_OPEN_MAX);
  int maxFd = openMax > 0 && openMax < 65536 ? static_cast<int>(openMax) : 65536;
  int keepFd = sharedClockFd();
  // A pipe that closes on exec tells the parent whether exec worked.
  int fds[2];
  if (pipe2(fds, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return -1;
  }
  pid_t pid = fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    close(fds[0]);
    close(fds[1]);
    return -1;
  }
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    setpgid(0, 0);
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (getppid() != parent) _exit(127);  // the parent died before prctl
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none,
                nullptr);  // scc run blocks SIGINT/SIGTERM for its signal thread
    closeOnExecFrom3(maxFd, keepFd);
    execv(argv[0], argv.data());
    int e = errno;
    (void)!write(fds[1], &e, sizeof e);
    _exit(127);
  }
  close(fds[1]);
  int e = 0;
  ssize_t n = read(fds[0], &e, sizeof e);
  close(fds[0]);
  if (n == static_cast<ssize_t>(sizeof e)) {
    waitpid(pid, nullptr, 0);
    error = "cannot run '" + command_.front() + "': " + std::strerror(e);
    return -1;
  }
  return pid;
}

bool OffererLauncher::start(const std::string& group, std::chrono::milliseconds timeout,
                            std::string& error) {
  pid_t pid = spawn(group, error);
  if (pid < 0) return false;
  Child* child = nullptr;
  {
    std::lock_guard lock(mutex_);
    children_.push_back(std::make_unique<Child>());
    child = children_.back().get();
    child->group = group;
    child->pid = pid;
    child->processGroup = pid;
  }
  child->watcher = std::thread([this, child] { watch(*child); });
  return waitReachable(group, pid, timeout, error);
}

bool OffererLauncher::waitReachable(const std::string& group, pid_t pid,
                                    std::chrono::milliseconds timeout, std::string& error) {
  auto deadline = std::chrono::steady_clock::now() + timeout;
  auto prx = communicator_->stringToProxy(offererProxy(group))->ice_connectionCached(false);
  while (std::chrono::steady_clock::now() < deadline) {
    if (locator_.waitForAdapter(offererName(group), std::chrono::milliseconds(20))) {
      try {
        prx->ice_ping();
        return true;
      } catch (const Ice::Exception&) {
        // registered a moment before it listens, or a stale registration of a dead one
      }
    }
    {
      std::lock_guard lock(mutex_);
      bool alive = false;
      for (const auto& c : children_)
        alive = alive || (c->group == group && c->pid == pid);
      if (!alive) {
        error =
            "the offerer of group '" + group + "' exited while starting (see its messages above)";
        return false;
      }
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  error = "the offerer of group '" + group + "' was not reachable within " +
          std::to_string(timeout.count()) + " ms";
  return false;
}

void OffererLauncher::watch(Child& child) {
  while (true) {
    pid_t pid = 0;
    {
      std::lock_guard lock(mutex_);
      pid = child.pid;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    std::string why = describeStatus(status);
    {
      std::lock_guard lock(mutex_);
      child.pid = -1;
      if (stopping_) {
        exited_.notify_all();
        return;
      }
    }
    // Crash recovery: a new process for the group; its visits' callers got Failure already
    // (their connections closed with the old process). What the old one left in its process
    // group (a wrapper's offerer) goes first.
    kill(-pid, SIGKILL);
    std::string error;
    pid_t next = spawn(child.group, error);
    {
      std::lock_guard lock(mutex_);
      child.pid = next;
      if (next > 0) child.processGroup = next;
      if (next < 0 || stopping_) {
        if (next > 0) kill(next, SIGKILL);
        exited_.notify_all();
        if (next < 0) return;
      }
    }
    restarts_.fetch_add(1);
    if (onRestart_) onRestart_(child.group, why);
  }
}

void OffererLauncher::stopAll(std::chrono::milliseconds grace) {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    // The whole process group: an SCC_OFFERER wrapper that does not exec has the offerer as
    // its child, in its group (the child made itself the group's leader before exec).
    for (const auto& c : children_) {
      if (c->pid > 0) kill(-c->pid, SIGTERM);
    }
  }
  {
    std::unique_lock lock(mutex_);
    auto allGone = [this] {
      for (const auto& c : children_) {
        if (c->pid > 0) return false;
      }
      return true;
    };
    auto deadline = std::chrono::steady_clock::now() + grace;
    if (!exited_.wait_until(lock, deadline, allGone)) {
      for (const auto& c : children_) {
        if (c->pid > 0) kill(-c->pid, SIGKILL);
      }
      exited_.wait(lock, allGone);
    }
    // What is left of a group once its leader is gone (a wrapper's offerer still breaking its
    // visits) gets the rest of the grace, then SIGKILL.
    for (const auto& c : children_) {
      if (c->processGroup <= 0) continue;
      while (kill(-c->processGroup, 0) == 0 && std::chrono::steady_clock::now() < deadline) {
        lock.unlock();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
        lock.lock();
      }
      if (kill(-c->processGroup, 0) == 0) kill(-c->processGroup, SIGKILL);
    }
  }
  for (const auto& c : children_) {
    if (c->watcher.joinable()) c->watcher.join();
  }
}

std::vector<pid_t> OffererLauncher::pids() const {
  std::lock_guard lock(mutex_);
  std::vector<pid_t> out;
  for (const auto& c : children_) {
    if (c->pid > 0) out.push_back(c->pid);
  }
  return out;
}

pid_t OffererLauncher::pidOf(const std::string& group) const {
  std::lock_guard lock(mutex_);
  for (const auto& c : children_) {
    if (c->group == group) return c->pid;
  }
  return -1;
}

}  // namespace scc::wire

#include "scc/runtime/ice/OffererLauncher.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>

#include "scc/runtime/ice/IceSetup.h"
#include "scc/runtime/ice/LocalLocator.h"

namespace scc::wire {

namespace {
std::string describeStatus(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}
}  // namespace

OffererLauncher::OffererLauncher(std::shared_ptr<Ice::Communicator> communicator,
                                 LocalLocator& locator, std::vector<std::string> command)
    : communicator_(std::move(communicator)), locator_(locator), command_(std::move(command)) {}

OffererLauncher::~OffererLauncher() {
  stopAll();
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
    // (their connections closed with the old process).
    std::string error;
    pid_t next = spawn(child.group, error);
    {
      std::lock_guard lock(mutex_);
      child.pid = next;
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
    for (const auto& c : children_) {
      if (c->pid > 0) kill(c->pid, SIGTERM);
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
    if (!exited_.wait_for(lock, grace, allGone)) {
      for (const auto& c : children_) {
        if (c->pid > 0) kill(c->pid, SIGKILL);
      }
      exited_.wait(lock, allGone);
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

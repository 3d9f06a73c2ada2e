#include "scc/testing/ChildProcess.h"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace scc::testing {

namespace {

// Opens the three descriptors the child gets before the fork: after it only async-signal-safe
// calls are allowed.
struct Descriptors {
  int in = -1, out = -1, err = -1;
  ~Descriptors() {
    for (int fd : {in, out, err}) {
      if (fd >= 0) close(fd);
    }
  }
};

}  // namespace

std::optional<ChildProcess> ChildProcess::start(const std::string& program,
                                                const std::vector<std::string>& arguments,
                                                const std::filesystem::path& out,
                                                const std::filesystem::path& err,
                                                std::string& error) {
  std::vector<std::string> args;
  args.push_back(program);
  args.insert(args.end(), arguments.begin(), arguments.end());
  std::vector<char*> argv;
  for (std::string& a : args)
    argv.push_back(a.data());
  argv.push_back(nullptr);

  Descriptors fds;
  fds.in = open("/dev/null", O_RDONLY | O_CLOEXEC);
  fds.out = open(out.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  fds.err = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0600);
  if (fds.in < 0 || fds.out < 0 || fds.err < 0) {
    error = std::string("cannot open the output files of the run: ") + std::strerror(errno);
    return std::nullopt;
  }
  // A pipe that closes on exec tells the parent whether exec worked.
  int report[2];
  if (pipe2(report, O_CLOEXEC) != 0) {
    error = std::string("pipe: ") + std::strerror(errno);
    return std::nullopt;
  }
  pid_t parent = getpid();
  pid_t pid = fork();
  if (pid < 0) {
    error = std::string("fork: ") + std::strerror(errno);
    close(report[0]);
    close(report[1]);
    return std::nullopt;
  }
  if (pid == 0) {
    setpgid(0, 0);
    // SIGTERM, not SIGKILL: scc run then stops its offerers itself.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (getppid() != parent) _exit(127);  // scc test died before prctl
    // scc test blocks the signals it waits for; the run must get them as usual.
    sigset_t none;
    sigemptyset(&none);
    sigprocmask(SIG_SETMASK, &none, nullptr);
    dup2(fds.in, STDIN_FILENO);
    dup2(fds.out, STDOUT_FILENO);
    dup2(fds.err, STDERR_FILENO);
    execv(argv[0], argv.data());
    int e = errno;
    (void)!write(report[1], &e, sizeof e);
    _exit(127);
  }
  // The child's own setpgid may not have run yet; a signal to the group before it would miss.
  setpgid(pid, pid);
  close(report[1]);
  int e = 0;
  ssize_t n = 0;
  do {
    n = read(report[0], &e, sizeof e);
  } while (n < 0 && errno == EINTR);
  close(report[0]);
  if (n == static_cast<ssize_t>(sizeof e)) {
    waitpid(pid, nullptr, 0);
    error = "cannot run '" + program + "': " + std::strerror(e);
    return std::nullopt;
  }
  return ChildProcess(pid);
}

void ChildProcess::signalGroup(int signal) const {
  if (!reaped_) kill(-pid_, signal);
}

bool ChildProcess::ended(int& status) {
  if (reaped_) return true;
  pid_t r = waitpid(pid_, &status, WNOHANG);
  if (r == pid_) {
    reaped_ = true;
    return true;
  }
  return false;
}

std::string describeWaitStatus(int status) {
  if (WIFSIGNALED(status)) return std::string("killed by signal ") + strsignal(WTERMSIG(status));
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

}  // namespace scc::testing

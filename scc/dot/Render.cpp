#include "scc/dot/Render.h"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <ctime>

extern char** environ;

namespace scc::dot {

namespace {

std::string commandText(const std::vector<std::string>& command) {
  std::string s;
  for (const std::string& a : command) {
    if (!s.empty()) s += ' ';
    s += a;
  }
  return s;
}

std::string describeStatus(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const char* name = strsignal(WTERMSIG(status));
    return std::string("was killed by signal ") + (name != nullptr ? name : "?");
  }
  return "ended with wait status " + std::to_string(status);
}

void closeFd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

// SIGPIPE blocked in this thread while writing to the child (a renderer that exits without
// reading all of its input must not kill scc); one that was raised here is taken back.
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_);
    sigaddset(&pipe_, SIGPIPE);
    sigset_t pending;
    sigemptyset(&pending);
    sigpending(&pending);
    wasPending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_, &old_);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;
  ~SigpipeBlock() {
    if (!wasPending_) {
      timespec zero{0, 0};
      while (sigtimedwait(&pipe_, nullptr, &zero) == SIGPIPE) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }

 private:
  sigset_t pipe_;
  sigset_t old_;
  bool wasPending_ = false;
};

}  // namespace

std::vector<std::string> svgCommand(Layout layout) {
  if (layout == Layout::Editor) return {"neato", "-n", "-Tsvg"};
  return {"dot", "-Tsvg"};
}

RenderResult render(const std::vector<std::string>& command, const std::string& input) {
  RenderResult result;
  std::string what = commandText(command);
  int in[2] = {-1, -1};
  int out[2] = {-1, -1};
  if (::pipe2(in, O_CLOEXEC) != 0 || ::pipe2(out, O_CLOEXEC) != 0) {
    result.message = "cannot run " + what + ": " + std::strerror(errno);
    closeFd(in[0]);
    closeFd(in[1]);
    return result;
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in[0], STDIN_FILENO);
  posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t none;
  sigemptyset(&none);
  sigset_t pipeOnly;
  sigemptyset(&pipeOnly);
  sigaddset(&pipeOnly, SIGPIPE);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &pipeOnly);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF);

  std::vector<char*> argv;
  for (const std::string& a : command)
    argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid = -1;
  int rc = posix_spawnp(&pid, argv[0], &actions, &attr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  closeFd(in[0]);
  closeFd(out[1]);
  if (rc != 0) {
    closeFd(in[1]);
    closeFd(out[0]);
    result.status =
        rc == ENOENT ? RenderResult::Status::NotInstalled : RenderResult::Status::Failed;
    result.message = "cannot run " + what + ": " + std::strerror(rc);
    return result;
  }

  // Feed the input and collect the output at once: either pipe may fill up first.
  {
    SigpipeBlock block;
    ::fcntl(in[1], F_SETFL, ::fcntl(in[1], F_GETFL) | O_NONBLOCK);
    std::size_t written = 0;
    if (input.empty()) closeFd(in[1]);
    char buf[65536];
    while (in[1] >= 0 || out[0] >= 0) {
      pollfd fds[2];
      nfds_t n = 0;
      if (out[0] >= 0) fds[n++] = {out[0], POLLIN, 0};
      if (in[1] >= 0) fds[n++] = {in[1], POLLOUT, 0};
      if (::poll(fds, n, -1) < 0) {
        if (errno == EINTR) continue;
        break;
      }
      for (nfds_t k = 0; k < n; ++k) {
        if (fds[k].revents == 0) continue;
        if (fds[k].fd == out[0]) {
          ssize_t got = ::read(out[0], buf, sizeof buf);
          if (got > 0) {
            result.output.append(buf, static_cast<std::size_t>(got));
          } else if (got == 0 || errno != EINTR) {
            closeFd(out[0]);
          }
        } else {
          ssize_t put = ::write(in[1], input.data() + written, input.size() - written);
          if (put > 0) {
            written += static_cast<std::size_t>(put);
            if (written == input.size()) closeFd(in[1]);
          } else if (put < 0 && errno != EINTR && errno != EAGAIN) {
            closeFd(in[1]);  // EPIPE: it stopped reading; its exit status says why
          }
        }
      }
    }
    closeFd(in[1]);
    closeFd(out[0]);
  }

  int status = 0;
  while (::waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      result.message = what + ": " + std::strerror(errno);
      return result;
    }
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) {
    result.status = RenderResult::Status::Ok;
    return result;
  }
  result.message = what + " " + describeStatus(status);
  return result;
}

}  // namespace scc::dot

#pragma once
// A real `scc run` as a child process of a test, with its output in a file the test reads.
#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace scc::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs `scc run ARGS...` with its standard output and error in `log`; returns its PID.
inline pid_t spawnSccRun(const std::vector<std::string>& args, const std::string& log) {
  std::vector<std::string> argv = {SCC_BINARY, "run"};
  argv.insert(argv.end(), args.begin(), args.end());
  std::vector<char*> raw;
  for (std::string& a : argv)
    raw.push_back(a.data());
  raw.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, 1, 2);
  pid_t pid = -1;
  if (posix_spawn(&pid, raw[0], &actions, nullptr, raw.data(), environ) != 0) pid = -1;
  posix_spawn_file_actions_destroy(&actions);
  return pid;
}

// True once `pid` has exited (and is reaped) within 10 s.
inline bool waitedFor(pid_t pid) {
  for (int i = 0; i < 1000; ++i) {
    if (waitpid(pid, nullptr, WNOHANG) == pid) return true;
    usleep(10000);
  }
  return false;
}

// Stops the scc run by its PID (SIGINT, then SIGKILL) if the test ends before it does, so a
// failed assertion leaves no run and no offerer behind.
class StopsAtEnd {
 public:
  explicit StopsAtEnd(pid_t pid) : pid_(pid) {}
  ~StopsAtEnd() {
    if (pid_ <= 0 || waitpid(pid_, nullptr, WNOHANG) != 0) return;
    kill(pid_, SIGINT);
    if (waitedFor(pid_)) return;
    kill(pid_, SIGKILL);
    waitpid(pid_, nullptr, 0);
  }
  StopsAtEnd(const StopsAtEnd&) = delete;
  StopsAtEnd& operator=(const StopsAtEnd&) = delete;

 private:
  pid_t pid_;
};

}  // namespace scc::test

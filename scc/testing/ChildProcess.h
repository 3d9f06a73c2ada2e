#pragma once
// One program run as a child of scc test, in a process group of its own: a Ctrl-C in the
// terminal reaches scc test only, which then stops each child's whole group (the child and
// the offerers it started), and a child never outlives scc test (PR_SET_PDEATHSIG).
#include <sys/types.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace scc::testing {

class ChildProcess {
 public:
  // Starts `program` with `arguments` (argv[1]...), standard input from /dev/null, standard
  // output and error into the two files. Nullopt and `error` set when it cannot be started.
  static std::optional<ChildProcess> start(const std::string& program,
                                           const std::vector<std::string>& arguments,
                                           const std::filesystem::path& out,
                                           const std::filesystem::path& err, std::string& error);

  [[nodiscard]] pid_t pid() const { return pid_; }
  // Sends `signal` to the child's process group (nothing once it has been reaped).
  void signalGroup(int signal) const;
  // Reaps the child if it has ended; its wait status is then in `status`.
  bool ended(int& status);

 private:
  explicit ChildProcess(pid_t pid) : pid_(pid) {}
  pid_t pid_;
  bool reaped_ = false;
};

// "exited with status 2", "killed by signal Killed": a wait status in words.
std::string describeWaitStatus(int status);

}  // namespace scc::testing

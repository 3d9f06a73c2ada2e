#include "scc/testing/TestRunner.h"

#include <signal.h>

#include <chrono>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>

#include "scc/support/TempFolder.h"
#include "scc/testing/ChildProcess.h"
#include "scc/testing/RunRecord.h"
#include "scc/testing/Verdict.h"

namespace scc::testing {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

// A killed child gets this long to go after SIGTERM (scc run breaks the chart and stops its
// offerers in that time) before SIGKILL.
constexpr auto kTermGrace = std::chrono::seconds(2);
// The most of a run's output kept for the report: the end, where the reason is.
constexpr std::size_t kOutputLimit = 1 << 20;
// How often the runner looks at its children when no signal comes (a SIGCHLD wakes it).
constexpr auto kPoll = std::chrono::milliseconds(50);

std::string readTail(const fs::path& path) {
  std::ifstream in(path, std::ios::binary | std::ios::ate);
  if (!in) return {};
  auto size = static_cast<std::size_t>(in.tellg());
  std::size_t skip = size > kOutputLimit ? size - kOutputLimit : 0;
  in.seekg(static_cast<std::streamoff>(skip));
  std::string text(size - skip, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (skip > 0) text = "[the first " + std::to_string(skip) + " bytes are left out]\n" + text;
  return text;
}

// The signals the runner waits for, blocked while it runs.
class BlockedSignals {
 public:
  BlockedSignals() {
    sigemptyset(&set_);
    for (int s : {SIGINT, SIGTERM, SIGHUP, SIGQUIT, SIGCHLD})
      sigaddset(&set_, s);
    pthread_sigmask(SIG_BLOCK, &set_, &old_);
  }
  ~BlockedSignals() {
    // A signal that came while blocked must not act now (Ctrl-C after the summary is fine).
    pthread_sigmask(SIG_SETMASK, &old_, nullptr);
  }
  BlockedSignals(const BlockedSignals&) = delete;
  BlockedSignals& operator=(const BlockedSignals&) = delete;

  // The signal that came within `wait`, or 0.
  int wait(Clock::duration wait) const {
    auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(wait).count();
    if (ns < 0) ns = 0;
    timespec ts{static_cast<time_t>(ns / 1000000000), static_cast<long>(ns % 1000000000)};
    int s = sigtimedwait(&set_, nullptr, &ts);
    return s > 0 ? s : 0;
  }

 private:
  sigset_t set_{};
  sigset_t old_{};
};

struct Running {
  std::size_t index;
  TempFolder folder;
  ChildProcess child;
  Clock::time_point start;
  Clock::time_point deadline;
  std::optional<Clock::time_point> killAt;  // SIGTERM sent; SIGKILL then
  bool killSent = false;
  RunEnd end;
};

class Runner {
 public:
  Runner(const std::vector<TestCase>& tests, const RunnerOptions& options, const TestDone& done)
      : tests_(tests), options_(options), done_(done) {
    summary_.results.resize(tests.size());
    summary_.ran.assign(tests.size(), false);
  }

  RunSummary run() {
    BlockedSignals signals;
    std::size_t next = 0;
    // The skipped ones first: they take no time.
    for (std::size_t i = 0; i < tests_.size(); ++i) {
      if (!tests_[i].skip) continue;
      summary_.ran[i] = true;
      TestResult& r = summary_.results[i];
      r.status = TestResult::Status::Skipped;
      r.reason = *tests_[i].skip;
      done_(i, r);
    }
    while (true) {
      while (summary_.stoppedBy.empty() && summary_.error.empty() &&
             running_.size() < std::max(1U, options_.jobs) && next < tests_.size()) {
        if (!tests_[next].skip) start(next);
        ++next;
      }
      if (running_.empty()) break;
      if (int s = signals.wait(untilNextDeadline()); s != 0 && s != SIGCHLD) stopAll(s);
      reap();
      enforceDeadlines();
    }
    return std::move(summary_);
  }

 private:
  void start(std::size_t index) {
    const TestCase& test = tests_[index];
    std::string error;
    auto folder = TempFolder::create(error, "scc-test");
    if (!folder) {
      summary_.error = error;
      return;
    }
    std::vector<std::string> args = test.runArguments;
    // Before GROUPFILE and STATE, the last two.
    std::vector<std::string> own = {"--result=" + (folder->path() / "result.json").string(),
                                    "--trace=" + (folder->path() / "trace.jsonl").string(),
                                    "--timeout-ms=" + std::to_string(test.timeoutMs)};
    args.insert(args.end() - 2, own.begin(), own.end());
    auto child = ChildProcess::start(options_.program, args, folder->path() / "stdout",
                                     folder->path() / "stderr", error);
    if (!child) {
      summary_.error = error;
      return;
    }
    summary_.ran[index] = true;
    Clock::time_point now = Clock::now();
    running_.push_back(std::make_unique<Running>(
        Running{index, std::move(*folder), *child, now,
                now + std::chrono::milliseconds(test.timeoutMs + options_.killAfterMs),
                std::nullopt, false, RunEnd{}}));
    running_.back()->end.killAfterMs = options_.killAfterMs;
  }

  Clock::duration untilNextDeadline() const {
    Clock::time_point now = Clock::now();
    Clock::duration wait = kPoll;
    for (const auto& r : running_) {
      Clock::time_point at = r->killAt ? *r->killAt : r->deadline;
      if (!r->killSent) wait = std::min<Clock::duration>(wait, at - now);
    }
    return wait;
  }

  void terminate(Running& r) {
    if (r.killAt) return;
    r.child.signalGroup(SIGTERM);
    r.killAt = Clock::now() + kTermGrace;
  }

  void stopAll(int signal) {
    // A second signal while the runs are stopping (a second Ctrl-C) does not wait for them.
    if (!summary_.stoppedBy.empty()) {
      for (auto& r : running_) {
        r->child.signalGroup(SIGKILL);
        r->killSent = true;
      }
      return;
    }
    const char* name = sigabbrev_np(signal);
    summary_.stoppedBy = std::string("SIG") + (name != nullptr ? name : "?");
    for (auto& r : running_) {
      r->end.interrupted = true;
      terminate(*r);
    }
  }

  void enforceDeadlines() {
    Clock::time_point now = Clock::now();
    for (auto& r : running_) {
      if (!r->killAt && now >= r->deadline) {
        r->end.killed = true;
        terminate(*r);
      } else if (r->killAt && !r->killSent && now >= *r->killAt) {
        r->child.signalGroup(SIGKILL);
        r->killSent = true;
      }
    }
  }

  void reap() {
    for (auto it = running_.begin(); it != running_.end();) {
      int status = 0;
      if (!(*it)->child.ended(status)) {
        ++it;
        continue;
      }
      (*it)->end.waitStatus = status;
      finish(**it);
      it = running_.erase(it);
    }
  }

  void finish(Running& r) {
    TestResult& result = summary_.results[r.index];
    result.durationMs = std::chrono::duration<double, std::milli>(Clock::now() - r.start).count();
    const fs::path& dir = r.folder.path();
    result.output = readTail(dir / "stdout");
    result.errors = readTail(dir / "stderr");
    RunRecord record = readRunRecord(dir / "result.json", dir / "trace.jsonl");
    std::size_t n = record.traceLines.size();
    std::size_t first = n > options_.traceEvents ? n - options_.traceEvents : 0;
    result.lastTraceEvents.assign(record.traceLines.begin() + static_cast<std::ptrdiff_t>(first),
                                  record.traceLines.end());
    judge(tests_[r.index], record, r.end, result);
    done_(r.index, result);
  }

  const std::vector<TestCase>& tests_;
  const RunnerOptions& options_;
  const TestDone& done_;
  std::vector<std::unique_ptr<Running>> running_;
  RunSummary summary_;
};

}  // namespace

RunSummary runTests(const std::vector<TestCase>& tests, const RunnerOptions& options,
                    const TestDone& done) {
  return Runner(tests, options, done).run();
}

}  // namespace scc::testing

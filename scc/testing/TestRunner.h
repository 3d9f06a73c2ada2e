#pragma once
// Runs tests as `scc run` children, up to `jobs` at once, each in its own process group with a
// private folder for its result, trace and output. scc run's own --timeout-ms stops a chart;
// the runner keeps a hard deadline behind it (the test's timeout and `killAfterMs`), after
// which it stops the child's process group (SIGTERM, SIGKILL 2 s later). SIGINT, SIGTERM,
// SIGHUP and SIGQUIT stop every running test the same way and start no more; a second signal
// kills them at once.
#include <functional>
#include <string>
#include <vector>

#include "scc/testing/TestCase.h"
#include "scc/testing/TestResult.h"

namespace scc::testing {

struct RunnerOptions {
  std::string program;           // the scc that runs each test (scc test's own binary)
  unsigned jobs = 1;             // tests at once
  long killAfterMs = 10000;      // the margin after a test's timeout
  std::size_t traceEvents = 20;  // the trace's last lines kept for the report
};

// Called on the calling thread as each test ends (skipped ones first), in the order they end.
using TestDone = std::function<void(std::size_t index, const TestResult& result)>;

struct RunSummary {
  std::vector<TestResult> results;  // by test index
  std::vector<bool> ran;            // false: a signal stopped scc test before it started
  std::string stoppedBy;            // "SIGINT" when a signal stopped the runner, else ""
  std::string error;                // a test could not be started (no fork, no temp folder)
};

// Blocks the signals above on the calling thread while it runs; call it before any other
// thread exists, or from a thread that owns them.
RunSummary runTests(const std::vector<TestCase>& tests, const RunnerOptions& options,
                    const TestDone& done);

}  // namespace scc::testing

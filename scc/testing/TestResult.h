#pragma once
// How one test went: what scc test prints for it and writes into the JUnit report.
#include <string>
#include <vector>

namespace scc::testing {

struct TestResult {
  enum class Status {
    Passed,
    Failed,   // the run ended and did not show what the test expects
    Error,    // the run did not get to an end: scc run could not start it, crashed or was killed
    Skipped,  // not run (skip="...", or scc test was stopped before it)
  };
  Status status = Status::Passed;
  std::string reason;     // why it failed, erred or was skipped; "" when it passed
  std::string type;       // the kind of failure, JUnit's failure/error type ("expectation", ...)
  double durationMs = 0;  // wall time of the run
  std::string output;     // the run's standard output
  std::string errors;     // and its standard error
  std::vector<std::string> lastTraceEvents;  // the trace's last lines, oldest first
};

}  // namespace scc::testing

#pragma once
// Whether a run shows what its test expects, and if not, a reason that says what was expected
// and what came: "end state Done expected, got Failed (event Failure: <reason>)".
#include "scc/testing/RunRecord.h"
#include "scc/testing/TestCase.h"
#include "scc/testing/TestResult.h"

namespace scc::testing {

// How the run ended, as the runner saw it.
struct RunEnd {
  int waitStatus = 0;        // of scc run
  bool killed = false;       // scc test killed it at the hard deadline
  bool interrupted = false;  // scc test was stopped (SIGINT, ...) while it ran
  long killAfterMs = 0;      // the margin after the test's timeout, for the message
};

// Sets status, reason and type of `result`.
void judge(const TestCase& test, const RunRecord& record, const RunEnd& end, TestResult& result);

}  // namespace scc::testing

#pragma once
// The checks of one test against the state it runs, before anything runs: each name must be
// one the state has and each value one of its parameter's type; every problem is a diagnostic
// at its line in the test file (SCC5003-SCC5006).
#include "scc/model/Group.h"
#include "scc/model/StatechartTest.h"
#include "scc/resolve/Workspace.h"
#include "scc/testing/TestCase.h"

namespace scc::testing {

struct StateUnderTest {
  const resolve::Workspace& ws;
  const model::Group& group;
  const model::State& state;
  bool inProcess;  // every group runs in the scc run process (ChartStates.h)
  bool simulated;  // the test has a simulated robot (scene, robot or scenario)
};

// True if every input and expectation of `test` is in order; `out` gets the expectations (the
// expected outputs in the plain encoding).
bool checkTest(const model::StatechartTest& test, const StateUnderTest& under,
               DiagnosticEngine& diags, Expectations& out);

}  // namespace scc::testing

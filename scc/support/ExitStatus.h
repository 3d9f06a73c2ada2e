#pragma once
// The exit status of scc and scc-offerer (scc(1), EXIT STATUS): CI jobs and scripts read it.

namespace scc {

enum ExitStatus : int {
  kExitOk = 0,
  kExitDiagnostics = 1,  // diagnostics with errors
  kExitUsage = 2,
  kExitRunFailed = 3,  // the statechart ran and ended in a failure
  kExitInternal = 4,
};

}  // namespace scc

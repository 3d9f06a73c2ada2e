#pragma once
// scc lint on one group: runs the lint matchers (LintMatchers.h) over the group's user code
// and reports each finding as an SCC40xx warning.
#include "scc/tooling/Tooling.h"

namespace scc::tooling {

void lintGroup(const LintJob& job, SourceManager& sources, DiagnosticEngine& diags);

}  // namespace scc::tooling

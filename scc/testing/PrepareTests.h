#pragma once
// From a test file to tests ready to run: each test's group and state found on its package
// path, checked (TestChecks.h), and its `scc run` command line made. Problems are diagnostics at
// their lines in the test file; a test with one is not returned.
#include <string>
#include <vector>

#include "scc/model/StatechartTest.h"
#include "scc/resolve/PackagePath.h"
#include "scc/support/DiagnosticEngine.h"
#include "scc/testing/TestCase.h"

namespace scc::testing {

// What scc test's command line adds to every test.
struct PrepareOptions {
  resolve::PackagePathOptions paths;     // -P and --no-default-package-path
  std::vector<std::string> pluginPaths;  // --plugin-path
  long defaultTimeoutMs = 60000;         // --timeout-ms: for a test without timeoutMs
};

// The package path of a test: the -P folders, the file's PackagePath folders, SCC_PACKAGE_PATH,
// the package of its group file, and scc's own packages (as scc run has them).
std::vector<TestCase> prepareTests(const model::StatechartTestFile& file, std::size_t fileIndex,
                                   const PrepareOptions& options, SourceManager& sources,
                                   DiagnosticEngine& diags);

// Two tests of one group with one name would be one testcase in a JUnit report (SCC5007).
void reportDuplicateNames(const std::vector<TestCase>& tests, DiagnosticEngine& diags);

}  // namespace scc::testing

#pragma once
// The JUnit XML report of scc test (--junit), in the form Jenkins, GitLab and other CI systems
// read: <testsuites>, a <testsuite> per test file, a <testcase> per test (classname: its group)
// with <failure>, <error> or <skipped>, and the run's output as <system-out>/<system-err>.
// tests/cli/test/junit.xsd is that form, and the tests check the report against it.
#include <chrono>
#include <string>
#include <string_view>
#include <vector>

#include "scc/testing/TestCase.h"
#include "scc/testing/TestResult.h"

namespace scc::testing {

struct JUnitReport {
  std::vector<std::string> files;  // the test files: one testsuite each, by TestCase::fileIndex
  const std::vector<TestCase>* tests = nullptr;
  const std::vector<TestResult>* results = nullptr;
  std::chrono::system_clock::time_point started;
  double durationMs = 0;
};

// The report as a document.
std::string junitXml(const JUnitReport& report, std::string& error);

// Writes `text` to `path` through a temporary file in its folder and a rename, so that a CI job
// never reads half a report; a folder at `path` is never replaced.
bool writeReportFile(const std::string& path, const std::string& text, std::string& error);

}  // namespace scc::testing

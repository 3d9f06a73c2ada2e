// scc test: reads test files (*.sctest.xml), checks them against their groups, runs each test as
// a `scc run` of its own and prints a line per test as it ends, then the totals; --junit writes
// the JUnit report. The work is in scc/testing.
#include <algorithm>
#include <cctype>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <thread>

#include "scc/support/Text.h"
#include "scc/testing/JUnitReport.h"
#include "scc/testing/PrepareTests.h"
#include "scc/testing/TestFiles.h"
#include "scc/testing/TestRunner.h"
#include "tools/Commands.h"
#include "tools/Session.h"

namespace scc::tools {
namespace fs = std::filesystem;
using testing::TestCase;
using testing::TestResult;

namespace {

int usageError(const std::string& message) {
  std::cerr << "scc test: " << message << '\n';
  return kExitUsage;
}

// The report must be writable before the tests take their time.
std::optional<std::string> junitPathError(const std::string& path) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) return "--junit '" + path + "' is a folder; name the file";
  fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    return "--junit '" + path + "': no folder '" + dir.string() + "'";
  return std::nullopt;
}

std::string milliseconds(double ms) {
  return std::to_string(static_cast<long>(ms + 0.5)) + " ms";
}

// The program each test runs: this scc itself, whatever its name on the PATH.
std::string selfProgram() {
  std::error_code ec;
  fs::path self = fs::read_symlink("/proc/self/exe", ec);
  return ec ? "/proc/self/exe" : self.string();
}

// What a user types to run the test by hand (the runner adds --result and --trace too).
std::string commandLine(const TestCase& t) {
  std::vector<std::string> args = t.runArguments;
  args.insert(args.end() - 2, "--timeout-ms=" + std::to_string(t.timeoutMs));
  std::string out = "scc";
  for (const std::string& a : args) {
    bool plain = !a.empty() && std::all_of(a.begin(), a.end(), [](char c) {
      return std::isalnum(static_cast<unsigned char>(c)) || std::strchr("-_./=:+,@%", c);
    });
    std::string quoted = "'";
    for (char c : a)
      quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
    out += " " + (plain ? a : quoted + "'");
  }
  return out;
}

void printIndented(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line))
    std::cout << "    " << line << '\n';
}

void printResult(const TestCase& t, const TestResult& r, bool outputOnFailure) {
  switch (r.status) {
    case TestResult::Status::Passed:
      std::cout << "PASS  " << t.name << "  (" << milliseconds(r.durationMs) << ")\n";
      break;
    case TestResult::Status::Skipped:
      std::cout << "SKIP  " << t.name << ": " << r.reason << '\n';
      break;
    case TestResult::Status::Failed:
    case TestResult::Status::Error:
      std::cout << "FAIL  " << t.name << "  (" << milliseconds(r.durationMs) << "): " << r.reason
                << '\n';
      if (outputOnFailure) {
        std::cout << "    " << t.file << ":" << t.loc.line << ": the test\n";
        std::cout << "    " << commandLine(t) << '\n';
        printIndented(r.output);
        printIndented(r.errors);
      }
      break;
  }
  std::cout.flush();
}

struct Totals {
  std::size_t passed = 0, failed = 0, skipped = 0, notRun = 0;
};

Totals count(const testing::RunSummary& summary) {
  Totals t;
  for (std::size_t i = 0; i < summary.results.size(); ++i) {
    if (!summary.ran[i]) {
      ++t.notRun;
      continue;
    }
    switch (summary.results[i].status) {
      case TestResult::Status::Passed:
        ++t.passed;
        break;
      case TestResult::Status::Skipped:
        ++t.skipped;
        break;
      default:
        ++t.failed;
        break;
    }
  }
  return t;
}

}  // namespace

int runTest(const TestOptions& options) {
  auto startedAt = std::chrono::system_clock::now();
  auto started = std::chrono::steady_clock::now();
  if (options.junit) {
    if (auto why = junitPathError(*options.junit)) return usageError(*why);
  }
  Session session(options.diagnostics);
  std::vector<std::string> files =
      testing::findTestFiles(options.inputs, session.sources, session.diags);
  std::vector<std::string> suites;  // the files read, by TestCase::fileIndex
  std::vector<TestCase> tests;
  testing::PrepareOptions prepare{options.paths, options.pluginPaths, options.timeoutMs};
  for (const std::string& f : files) {
    auto file = testing::readTestFile(f, session.sources, session.diags);
    if (!file) continue;
    auto prepared =
        testing::prepareTests(*file, suites.size(), prepare, session.sources, session.diags);
    suites.push_back(f);
    tests.insert(tests.end(), prepared.begin(), prepared.end());
  }
  testing::reportDuplicateNames(tests, session.diags);
  if (session.finish() != kExitOk) return kExitDiagnostics;

  testing::RunnerOptions runner;
  runner.program = selfProgram();
  runner.jobs =
      options.jobs != 0 ? options.jobs : std::max(1U, std::thread::hardware_concurrency());
  runner.killAfterMs = options.killAfterMs;
  testing::RunSummary summary =
      testing::runTests(tests, runner, [&](std::size_t i, const TestResult& r) {
        printResult(tests[i], r, options.outputOnFailure);
      });
  Totals totals = count(summary);

  std::cout << totals.passed << " passed, " << totals.failed << " failed";
  if (totals.skipped > 0) std::cout << ", " << totals.skipped << " skipped";
  std::cout << '\n';
  if (!summary.stoppedBy.empty() || !summary.error.empty()) {
    std::cerr << "scc test: "
              << (summary.error.empty() ? "stopped by " + summary.stoppedBy : summary.error);
    if (totals.notRun > 0)
      std::cerr << "; " << totals.notRun << (totals.notRun == 1 ? " test" : " tests") << " not run";
    std::cerr << '\n';
  }

  if (options.junit) {
    // A test that did not run is in the report as skipped, so that the counts add up.
    for (std::size_t i = 0; i < tests.size(); ++i) {
      if (summary.ran[i]) continue;
      summary.results[i].status = TestResult::Status::Skipped;
      summary.results[i].reason = "not run: scc test was stopped";
    }
    testing::JUnitReport report{
        suites, &tests, &summary.results, startedAt,
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started)
            .count()};
    std::string error;
    std::string xml = testing::junitXml(report, error);
    if (xml.empty() || !testing::writeReportFile(*options.junit, xml, error)) {
      std::cerr << "scc test: cannot write the JUnit report: " << error << '\n';
      return kExitInternal;
    }
  }
  if (!summary.error.empty()) return kExitInternal;
  return totals.failed == 0 && summary.stoppedBy.empty() ? kExitOk : kExitRunFailed;
}

}  // namespace scc::tools

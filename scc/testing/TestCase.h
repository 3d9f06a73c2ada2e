#pragma once
// One test, checked and ready to run: the `scc run` command line that runs it and what its run
// must show. Made from a test file's <StatechartTest> by prepareTests() (PrepareTests.h).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc::testing {

struct ExpectedOutput {
  std::string name;
  std::string value;    // JSON, in the plain encoding of the output's type
  std::string written;  // as the test file has it, for messages
  double tolerance = 0;
};

struct ExpectedVisits {
  std::string state;  // a path or a name, as written (RunRecord.h, countEntries)
  long count = 0;
};

// Where a simulated object or joint is at the end; positions in the plain encoding of a
// Vector3 ({"x":..,"y":..,"z":..}, mm).
struct ExpectedObject {
  std::string name;
  double x = 0, y = 0, z = 0;
  double tolerance = 0;
};
struct ExpectedJoint {
  std::string name;
  double value = 0;
  double tolerance = 0;
};

struct Expectations {
  std::string outcome = "finished";  // finished | failed | timedOut
  std::optional<std::string> endState;
  std::optional<std::string> event;
  std::vector<ExpectedOutput> outputs;
  std::vector<ExpectedVisits> visits;
  std::vector<ExpectedObject> objects;
  std::vector<ExpectedJoint> joints;
};

struct TestCase {
  std::string name;
  std::string group;          // the group's name (JUnit's classname)
  std::string state;          // the state under test, the top state of the run
  std::string file;           // the test file, as the user named it
  std::size_t fileIndex = 0;  // which of the test files (JUnit's testsuite)
  SourceLoc loc;              // its <StatechartTest>
  long timeoutMs = 0;
  std::optional<std::string> skip;  // not run, for this reason
  // The arguments of `scc run` but --result, --trace and --timeout-ms, which the runner adds.
  std::vector<std::string> runArguments;
  Expectations expect;
};

}  // namespace scc::testing

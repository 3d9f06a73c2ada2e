#pragma once
// A test file (*.sctest.xml) as written: tests of statecharts that `scc test` runs, each a state
// of a group to run with inputs, and what its run must show (scc-format(5), TEST FILES).
// Values and paths are kept as written; scc/testing checks them against the group.
#include <optional>
#include <string>
#include <vector>

#include "scc/support/SourceLocation.h"

namespace scc::model {

// <Input name value>: an input of the state under test, as JSON (scc run -i NAME=JSON).
struct TestInput {
  std::string name;
  std::string value;
  SourceLoc loc;
};

// <ExpectEndState name>, <ExpectEvent name>, <ExpectOutcome value>.
struct TestNamed {
  std::string name;
  SourceLoc loc;
};

// <ExpectOutput name value tolerance>: the output's value at the end; numbers (alone or as the
// components of vectors and poses) may differ from `value` by `tolerance`.
struct TestOutput {
  std::string name;
  std::string value;
  double tolerance = 0;
  SourceLoc loc;
};

// <ExpectObject name position tolerance>: where a movable object of the simulated scene is at
// the end (mm); <ExpectJoint name value tolerance>: a joint of the simulated robot (rad).
struct TestObject {
  std::string name;
  std::string position;  // a Vector3 as JSON, as written
  double tolerance = 0;
  SourceLoc loc;
};
struct TestJoint {
  std::string name;
  double value = 0;
  double tolerance = 0;
  SourceLoc loc;
};

// <ExpectVisits state count>: how many times a state (a path from the state under test, or a
// name anywhere under it) was entered.
struct TestVisits {
  std::string state;
  long count = 0;
  SourceLoc loc;
};

struct StatechartTest {
  std::string name;
  std::string group;  // a group file (a path) or a group's name
  std::string state;
  std::optional<long> timeoutMs;  // default: scc test --timeout-ms
  std::optional<std::string> profile;
  std::optional<std::string> scene;  // paths as written
  std::optional<std::string> robot;
  std::optional<std::string> scenario;
  std::optional<std::string> simSpeed;  // default: max
  bool singleProcess = false;
  std::optional<std::string> skip;  // why the test is not run
  std::vector<TestInput> inputs;
  std::optional<TestNamed> endState;
  std::optional<TestNamed> event;
  std::optional<TestNamed> outcome;  // finished | failed | timedOut; default finished
  std::vector<TestOutput> outputs;
  std::vector<TestVisits> visits;
  std::vector<TestObject> objects;
  std::vector<TestJoint> joints;
  SourceLoc loc;
};

// <PackagePath dir>: a folder on the package path of the file's tests.
struct TestPackagePath {
  std::string dir;
  SourceLoc loc;
};

struct StatechartTestFile {
  FileId file = kNoFile;
  std::vector<TestPackagePath> packagePath;
  std::vector<StatechartTest> tests;
};

}  // namespace scc::model

#include "scc/testing/Verdict.h"

#include <sys/wait.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "scc/support/Text.h"
#include "scc/testing/ChildProcess.h"
#include "scc/testing/ValueMatch.h"

namespace scc::testing {
namespace {

std::vector<std::string> lines(const std::string& text) {
  std::vector<std::string> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!trim(line).empty()) out.push_back(line);
  }
  return out;
}

// What scc run last said on standard error: its reason for stopping, as a rule.
std::string lastLine(const std::string& errors) {
  auto all = lines(errors);
  return all.empty() ? std::string() : all.back();
}

// The first error diagnostic, for a chart that does not validate.
std::string firstError(const std::string& errors) {
  for (const std::string& l : lines(errors)) {
    if (l.find(": error: ") != std::string::npos) return l;
  }
  return lastLine(errors);
}

// "scc run: stopped by SIGTERM while starting the offerers of X" -> "starting the offerers of X"
std::string stoppedPhase(const std::string& errors) {
  for (const std::string& l : lines(errors)) {
    std::size_t at = l.find(" while ");
    if (startsWith(l, "scc run: stopped by SIG") && at != std::string::npos)
      return l.substr(at + 7);
  }
  return {};
}

std::string activeStates(const RunRecord& record) {
  if (record.activeAtEnd.empty()) return "no state was active";
  return (record.activeAtEnd.size() == 1 ? "active state " : "active states ") +
         join(record.activeAtEnd, ", ");
}

std::string times(long n) {
  return std::to_string(n) + (n == 1 ? " time" : " times");
}

std::string formatMs(double ms) {
  std::ostringstream out;
  out << static_cast<long>(ms + 0.5) << " ms";
  return out.str();
}

std::string number(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

// " (±0.5)", or "" without a tolerance.
std::string tolerance(double t) {
  return t > 0 ? " (\u00b1" + number(t) + ")" : "";
}

// "(378.2, -124.7, 120.0) mm", the way scc run's report writes positions.
std::string point(const std::array<double, 3>& p) {
  char text[96];
  std::snprintf(text, sizeof text, "(%.1f, %.1f, %.1f) mm", p[0], p[1], p[2]);
  return text;
}

bool near(const std::array<double, 3>& a, const std::array<double, 3>& b, double tolerance) {
  for (std::size_t i = 0; i < 3; ++i) {
    if (std::fabs(a[i] - b[i]) > tolerance) return false;
  }
  return true;
}

void fail(TestResult& result, TestResult::Status status, const char* type, std::string reason) {
  result.status = status;
  result.type = type;
  result.reason = std::move(reason);
}

// No result file: scc run did not get the chart to an end of its own.
void judgeNoResult(const RunRecord& record, const RunEnd& end, TestResult& result) {
  const std::string& errors = result.errors;
  int s = end.waitStatus;
  std::string why;
  if (WIFEXITED(s) && WEXITSTATUS(s) == 1) {
    why = "scc run found errors in the chart: " + firstError(errors);
  } else if (WIFEXITED(s) && WEXITSTATUS(s) == 2) {
    why = "scc run refused to run it: " + lastLine(errors);
  } else {
    why = "scc run " + describeWaitStatus(s);
    if (std::string last = lastLine(errors); !last.empty()) why += ": " + last;
  }
  if (!record.resultError.empty()) why += " (" + record.resultError + ")";
  fail(result, TestResult::Status::Error, "run-error", why);
}

void judgeResult(const TestCase& test, const RunRecord& record, TestResult& result) {
  const RunRecord::Result& r = *record.result;
  const Expectations& e = test.expect;
  auto withReason = [&](std::string what) {
    return r.reason.empty() ? what : what + ": " + r.reason;
  };
  auto outcomeFailure = [&] {
    std::string got = "outcome " + e.outcome + " expected, got " + r.outcome;
    if (r.outcome == "finished") {
      got += " in end state " + r.endState + " (event " + r.event + ")";
    } else if (r.outcome == "timedOut") {
      got += " after " + formatMs(r.durationMs) + ", " + activeStates(record);
    } else {
      got = withReason(got);
    }
    fail(result, TestResult::Status::Failed, r.outcome == "timedOut" ? "timeout" : "outcome", got);
  };
  // A chart that reached an end state other than the one expected (one whose event is Failure
  // makes the outcome failed) is told by the end state and event it reached, when the test
  // expects those; otherwise by its outcome.
  bool reachedEnd = (r.outcome == "finished" || r.outcome == "failed") && !r.endState.empty();
  bool byEnd = reachedEnd && e.outcome != "timedOut" && (e.endState || e.event);
  if (r.outcome != e.outcome && !byEnd) {
    outcomeFailure();
    return;
  }
  std::vector<std::string> failures;
  if (e.endState && r.endState != *e.endState) {
    failures.push_back("end state " + *e.endState + " expected, got " +
                       (r.endState.empty() ? "none" : r.endState) + " (" +
                       withReason("event " + (r.event.empty() ? "none" : r.event)) + ")");
  }
  if (e.event && r.event != *e.event) {
    failures.push_back(
        withReason("event " + *e.event + " expected, got " + (r.event.empty() ? "none" : r.event)));
  }
  for (const ExpectedOutput& o : e.outputs) {
    std::string expected = "output " + o.name + " = " + o.written + tolerance(o.tolerance);
    auto it = r.outputs.find(o.name);
    if (it == r.outputs.end()) {
      failures.push_back(expected + " expected, it has no value");
    } else if (!valuesMatch(o.value, it->second, o.tolerance)) {
      failures.push_back(expected + " expected, got " + it->second);
    }
  }
  for (const ExpectedObject& o : e.objects) {
    std::string expected =
        "object " + o.name + " at " + point({o.x, o.y, o.z}) + tolerance(o.tolerance);
    auto it = r.objects.find(o.name);
    if (it == r.objects.end()) {
      std::vector<std::string> names;
      for (const auto& [name, p] : r.objects)
        names.push_back(name);
      failures.push_back(expected + " expected, the scene has no movable object '" + o.name + "'" +
                         (names.empty() ? "" : " (its objects: " + join(names, ", ") + ")"));
    } else if (!near(it->second, {o.x, o.y, o.z}, o.tolerance)) {
      failures.push_back(expected + " expected, got " + point(it->second));
    }
  }
  for (const ExpectedJoint& j : e.joints) {
    std::string expected = "joint " + j.name + " = " + number(j.value) + tolerance(j.tolerance);
    auto it = r.joints.find(j.name);
    if (it == r.joints.end()) {
      std::vector<std::string> names;
      for (const auto& [name, v] : r.joints)
        names.push_back(name);
      failures.push_back(expected + " expected, the robot has no joint '" + j.name + "'" +
                         (names.empty() ? "" : " (its joints: " + join(names, ", ") + ")"));
    } else if (std::fabs(it->second - j.value) > j.tolerance) {
      failures.push_back(expected + " expected, got " + number(it->second));
    }
  }
  for (const ExpectedVisits& v : e.visits) {
    long n = countEntries(record, test.state, v.state);
    if (n != v.count)
      failures.push_back(v.state + " entered " + times(v.count) + " expected, got " +
                         std::to_string(n));
  }
  if (!failures.empty()) {
    fail(result, TestResult::Status::Failed, "expectation", join(failures, "; "));
  } else if (r.outcome != e.outcome) {
    outcomeFailure();
  }
}

}  // namespace

void judge(const TestCase& test, const RunRecord& record, const RunEnd& end, TestResult& result) {
  result.status = TestResult::Status::Passed;
  if (end.interrupted) {
    fail(result, TestResult::Status::Error, "interrupted",
         "stopped: scc test was interrupted; " + activeStates(record));
    return;
  }
  if (end.killed) {
    // scc run says where it was when the SIGTERM came, if it got that far.
    std::string why = "no end within timeoutMs " + std::to_string(test.timeoutMs) + " and " +
                      std::to_string(end.killAfterMs) + " ms more: scc test stopped it";
    std::string phase = stoppedPhase(result.errors);
    if (!phase.empty()) why += " while " + phase;
    if (phase.empty() || !record.activeAtEnd.empty()) why += "; " + activeStates(record);
    fail(result, TestResult::Status::Error, "timeout", why);
    return;
  }
  if (!record.result) {
    judgeNoResult(record, end, result);
    return;
  }
  judgeResult(test, record, result);
}

}  // namespace scc::testing

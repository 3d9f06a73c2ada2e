#include "scc/testing/JUnitReport.h"

#include <unistd.h>

#include <ctime>
#include <filesystem>
#include <iomanip>
#include <sstream>

#include "scc/io/XmlTextWriter.h"
#include "scc/support/Files.h"

namespace scc::testing {
namespace fs = std::filesystem;

namespace {

// JUnit times are seconds.
std::string seconds(double ms) {
  std::ostringstream out;
  out << std::fixed << std::setprecision(3) << ms / 1000.0;
  return out.str();
}

// ISO 8601 without a zone, as JUnit has it: local time.
std::string timestamp(std::chrono::system_clock::time_point t) {
  std::time_t time = std::chrono::system_clock::to_time_t(t);
  std::tm tm{};
  localtime_r(&time, &tm);
  char text[32];
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%S", &tm);
  return text;
}

std::string hostname() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

struct Counts {
  std::size_t tests = 0, failures = 0, errors = 0, skipped = 0;
  double ms = 0;
  void add(const TestResult& r) {
    ++tests;
    failures += r.status == TestResult::Status::Failed ? 1 : 0;
    errors += r.status == TestResult::Status::Error ? 1 : 0;
    skipped += r.status == TestResult::Status::Skipped ? 1 : 0;
    ms += r.durationMs;
  }
};

void countAttributes(io::XmlTextWriter& w, const Counts& c) {
  w.attribute("tests", std::to_string(c.tests));
  w.attribute("failures", std::to_string(c.failures));
  w.attribute("errors", std::to_string(c.errors));
  w.attribute("skipped", std::to_string(c.skipped));
}

std::string details(const TestResult& r) {
  std::string text = r.reason + "\n";
  if (!r.lastTraceEvents.empty()) {
    text += "\nThe last " + std::to_string(r.lastTraceEvents.size()) +
            " events of the trace (scc-run(1), TRACE):\n";
    for (const std::string& line : r.lastTraceEvents)
      text += line + "\n";
  }
  return text;
}

void writeCase(io::XmlTextWriter& w, const TestCase& t, const TestResult& r) {
  w.start("testcase");
  w.attribute("classname", t.group);
  w.attribute("name", t.name);
  w.attribute("time", seconds(r.durationMs));
  w.attribute("file", t.file);
  if (t.loc.hasLine()) w.attribute("line", std::to_string(t.loc.line));
  switch (r.status) {
    case TestResult::Status::Passed:
      break;
    case TestResult::Status::Failed:
    case TestResult::Status::Error:
      w.start(r.status == TestResult::Status::Failed ? "failure" : "error");
      w.attribute("message", r.reason);
      w.attribute("type", r.type);
      w.cdata(details(r));
      w.end();
      break;
    case TestResult::Status::Skipped:
      w.start("skipped");
      w.attribute("message", r.reason);
      w.end();
      break;
  }
  if (!r.output.empty()) w.cdataElement("system-out", r.output);
  if (!r.errors.empty()) w.cdataElement("system-err", r.errors);
  w.end();
}

}  // namespace

std::string junitXml(const JUnitReport& report, std::string& error) {
  const auto& tests = *report.tests;
  const auto& results = *report.results;
  io::XmlTextWriter w;
  Counts all;
  std::vector<Counts> perFile(report.files.size());
  for (std::size_t i = 0; i < tests.size(); ++i) {
    all.add(results[i]);
    perFile[tests[i].fileIndex].add(results[i]);
  }
  std::string when = timestamp(report.started);
  w.start("testsuites");
  w.attribute("name", "scc test");
  countAttributes(w, all);
  w.attribute("time", seconds(report.durationMs));
  w.attribute("timestamp", when);
  std::string host = hostname();
  for (std::size_t f = 0; f < report.files.size(); ++f) {
    w.start("testsuite");
    w.attribute("name", report.files[f]);
    countAttributes(w, perFile[f]);
    w.attribute("time", seconds(perFile[f].ms));
    w.attribute("timestamp", when);
    w.attribute("hostname", host);
    w.attribute("file", report.files[f]);
    for (std::size_t i = 0; i < tests.size(); ++i) {
      if (tests[i].fileIndex == f) writeCase(w, tests[i], results[i]);
    }
    w.end();
  }
  w.end();
  std::optional<std::string> text = w.finish();
  if (!text) {
    error = "libxml2 failed to write the report";
    return {};
  }
  return *text;
}

bool writeReportFile(const std::string& path, const std::string& text, std::string& error) {
  std::error_code ec;
  if (fs::is_directory(fs::symlink_status(path, ec))) {
    error = "'" + path + "' is a folder; name the report file to write";
    return false;
  }
  return replaceFile(path, text, std::nullopt, error);
}

}  // namespace scc::testing

#include "scc/testing/JUnitReport.h"

#include <libxml/xmlwriter.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <iomanip>
#include <memory>
#include <sstream>

namespace scc::testing {
namespace fs = std::filesystem;

namespace {

const xmlChar* x(const char* s) {
  return reinterpret_cast<const xmlChar*>(s);
}

struct BufferFree {
  void operator()(xmlBufferPtr b) const { xmlBufferFree(b); }
};
struct WriterFree {
  void operator()(xmlTextWriterPtr w) const { xmlFreeTextWriter(w); }
};

// The writer's calls return < 0 on failure; the first failure spoils the document. Every text
// goes through xmlSafeText.
class Writer {
 public:
  explicit Writer(xmlTextWriterPtr w) : w_(w) {}
  [[nodiscard]] bool ok() const { return ok_; }
  void check(int rc) { ok_ = ok_ && rc >= 0; }
  void start(const char* name) { check(xmlTextWriterStartElement(w_, x(name))); }
  void end() { check(xmlTextWriterEndElement(w_)); }
  void attribute(const char* name, std::string_view value) {
    std::string safe = xmlSafeText(value);
    check(xmlTextWriterWriteAttribute(w_, x(name), x(safe.c_str())));
  }
  // Long text (a run's output, the trace's lines full of quotes) reads better as CDATA. A
  // "]]>" in it would end the section: it is split there, "]]" ending one section and ">"
  // starting the next.
  void cdata(std::string_view text) {
    std::string safe = xmlSafeText(text);
    std::size_t from = 0;
    while (true) {
      std::size_t at = safe.find("]]>", from);
      std::string part = safe.substr(from, at == std::string::npos ? at : at + 2 - from);
      check(xmlTextWriterWriteCDATA(w_, x(part.c_str())));
      if (at == std::string::npos) break;
      from = at + 2;
    }
  }
  void element(const char* name, std::string_view content) {
    start(name);
    cdata(content);
    end();
  }

 private:
  xmlTextWriterPtr w_;
  bool ok_ = true;
};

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

void countAttributes(Writer& w, const Counts& c) {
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

void writeCase(Writer& w, const TestCase& t, const TestResult& r) {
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
  if (!r.output.empty()) w.element("system-out", r.output);
  if (!r.errors.empty()) w.element("system-err", r.errors);
  w.end();
}

// One UTF-8 sequence at `i`: its code point and length, or length 0 when it is not valid.
std::pair<char32_t, std::size_t> decode(std::string_view s, std::size_t i) {
  auto byte = [&](std::size_t k) { return static_cast<unsigned char>(s[k]); };
  unsigned char b = byte(i);
  if (b < 0x80) return {b, 1};
  std::size_t n = 0;
  if (b >= 0xC2 && b < 0xE0) n = 2;
  if (b >= 0xE0 && b < 0xF0) n = 3;
  if (b >= 0xF0 && b < 0xF5) n = 4;
  if (n == 0 || i + n > s.size()) return {0, 0};
  char32_t c = b & (n == 2 ? 0x1F : n == 3 ? 0x0F : 0x07);
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {0, 0};
    c = (c << 6) | (byte(i + k) & 0x3F);
  }
  // Overlong forms, surrogates and what lies beyond Unicode are not UTF-8.
  if ((n == 3 && c < 0x800) || (n == 4 && (c < 0x10000 || c > 0x10FFFF)) ||
      (c >= 0xD800 && c <= 0xDFFF)) {
    return {0, 0};
  }
  return {c, n};
}

bool xmlChar10(char32_t c) {
  return c == 0x9 || c == 0xA || c == 0xD || (c >= 0x20 && c <= 0xD7FF) ||
         (c >= 0xE000 && c <= 0xFFFD) || (c >= 0x10000 && c <= 0x10FFFF);
}

}  // namespace

std::string xmlSafeText(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t i = 0; i < text.size();) {
    auto [c, n] = decode(text, i);
    if (n == 0 || !xmlChar10(c)) {
      out += "\xEF\xBF\xBD";
      i += n == 0 ? 1 : n;
      continue;
    }
    out.append(text.substr(i, n));
    i += n;
  }
  return out;
}

std::string junitXml(const JUnitReport& report, std::string& error) {
  std::unique_ptr<xmlBuffer, BufferFree> buffer(xmlBufferCreate());
  std::unique_ptr<xmlTextWriter, WriterFree> writer(buffer ? xmlNewTextWriterMemory(buffer.get(), 0)
                                                           : nullptr);
  if (!writer) {
    error = "libxml2 could not create a writer";
    return {};
  }
  const auto& tests = *report.tests;
  const auto& results = *report.results;
  Writer w(writer.get());
  w.check(xmlTextWriterSetIndent(writer.get(), 1));
  w.check(xmlTextWriterSetIndentString(writer.get(), x("  ")));
  w.check(xmlTextWriterStartDocument(writer.get(), nullptr, "UTF-8", nullptr));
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
  w.check(xmlTextWriterEndDocument(writer.get()));
  writer.reset();  // flushes into the buffer
  if (!w.ok()) {
    error = "libxml2 failed to write the report";
    return {};
  }
  return {reinterpret_cast<const char*>(xmlBufferContent(buffer.get())),
          static_cast<std::size_t>(xmlBufferLength(buffer.get()))};
}

bool writeReportFile(const std::string& path, const std::string& text, std::string& error) {
  std::error_code ec;
  fs::path target(path);
  if (fs::is_directory(fs::symlink_status(target, ec))) {
    error = "'" + path + "' is a folder; name the report file to write";
    return false;
  }
  fs::path dir = target.parent_path().empty() ? fs::path(".") : target.parent_path();
  std::string tmp = (dir / ("." + target.filename().string() + ".XXXXXX")).string();
  int fd = mkstemp(tmp.data());
  if (fd < 0) {
    error = "cannot write in '" + dir.string() + "': " + std::strerror(errno);
    return false;
  }
  std::size_t done = 0;
  while (done < text.size()) {
    ssize_t n = write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    done += static_cast<std::size_t>(n);
  }
  // mkstemp makes it 0600; a report is for everyone who may read the folder.
  bool ok = done == text.size() && fchmod(fd, 0644) == 0;
  ok = close(fd) == 0 && ok;
  if (!ok || std::rename(tmp.c_str(), path.c_str()) != 0) {
    error = "cannot write '" + path + "': " + std::strerror(errno);
    std::remove(tmp.c_str());
    return false;
  }
  return true;
}

}  // namespace scc::testing

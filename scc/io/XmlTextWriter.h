#pragma once
// The XML files scc writes that are not statecharts (scc test's JUnit report, scc deploy's
// IceGrid descriptor), through libxml2's xmlTextWriter: UTF-8, indented by two spaces. The first
// call libxml2 refuses spoils the document, and finish() says so. Every text goes through
// xmlSafeText: what a run printed or a user named may hold anything.
#include <memory>
#include <optional>
#include <string>
#include <string_view>

namespace scc::io {

class XmlTextWriter {
 public:
  XmlTextWriter();  // starts the document
  ~XmlTextWriter();
  XmlTextWriter(const XmlTextWriter&) = delete;
  XmlTextWriter& operator=(const XmlTextWriter&) = delete;

  void start(const char* name);
  void end();
  void attribute(const char* name, std::string_view value);
  // <name>text</name>
  void element(const char* name, std::string_view text);
  // <name><![CDATA[text]]></name>: long text full of quotes (a run's output) reads better so.
  void cdataElement(const char* name, std::string_view text);
  void cdata(std::string_view text);
  // "--" may not occur in a comment (a path could hold it): it becomes "- -".
  void comment(std::string_view text);

  // Ends the document: its text, or nullopt when libxml2 failed on the way.
  std::optional<std::string> finish();

 private:
  struct Buffers;
  void check(int rc) { ok_ = ok_ && rc >= 0; }
  std::unique_ptr<Buffers> b_;
  bool ok_ = true;
};

// Text fit for XML 1.0: invalid UTF-8 and the control characters XML forbids become U+FFFD.
std::string xmlSafeText(std::string_view text);

}  // namespace scc::io

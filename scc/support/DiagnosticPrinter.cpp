#include "scc/support/DiagnosticPrinter.h"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string_view>

namespace scc {
namespace {

constexpr std::size_t kCaretWindow = 120;  // longer lines are shown around the column

const char* colorOf(Severity s) {
  switch (s) {
    case Severity::Note:
      return "\x1b[1;36m";
    case Severity::Warning:
      return "\x1b[1;35m";
    case Severity::Error:
      return "\x1b[1;31m";
  }
  return "";
}

// Length of the well-formed UTF-8 sequence that starts at s[i], or 0 if there is none.
std::size_t utf8Length(std::string_view s, std::size_t i) {
  auto lead = static_cast<unsigned char>(s[i]);
  std::size_t n = lead < 0x80           ? 1
                  : (lead >> 5) == 0x6  ? 2
                  : (lead >> 4) == 0xE  ? 3
                  : (lead >> 3) == 0x1E ? 4
                                        : 0;
  if (n == 0 || i + n > s.size()) return 0;
  for (std::size_t k = 1; k < n; ++k) {
    if ((static_cast<unsigned char>(s[i + k]) & 0xC0) != 0x80) return 0;
  }
  return n;
}

bool isContinuationByte(char c) {
  return (static_cast<unsigned char>(c) & 0xC0) == 0x80;
}

// The source line as it may be shown on a terminal: control characters and broken UTF-8 (a
// binary file, a line cut in the middle of a character) become '?', so that no escape sequence
// reaches the terminal. `marker` gets the blanks that put a caret under byte `caretByte`, one
// per character (a tab stays a tab so that it lines up).
void renderLine(std::string_view line, std::size_t caretByte, std::string& shown,
                std::string& marker) {
  for (std::size_t i = 0; i < line.size();) {
    std::size_t n = utf8Length(line, i);
    auto c = static_cast<unsigned char>(line[i]);
    bool printable = n > 1 || (n == 1 && (c == '\t' || (c >= 0x20 && c != 0x7F)));
    if (printable) {
      shown.append(line.substr(i, n));
    } else {
      shown += '?';
      n = 1;
    }
    if (i < caretByte) marker += c == '\t' ? '\t' : ' ';
    i += n;
  }
}

void printCaret(std::ostream& out, const SourceManager& sources, SourceLoc loc, bool color) {
  if (!loc.valid() || !loc.hasLine()) return;
  std::string_view line = sources.lineText(loc.file, loc.line);
  if (line.empty()) return;
  std::size_t col = loc.column == 0 ? 0 : loc.column - 1;
  std::size_t begin = 0;
  bool cutEnd = false;
  if (line.size() > kCaretWindow) {
    begin = col > kCaretWindow / 2 ? col - kCaretWindow / 2 : 0;
    // Start on a character, not inside one.
    while (begin > 0 && begin < line.size() && isContinuationByte(line[begin]))
      --begin;
    cutEnd = begin + kCaretWindow < line.size();
    line = line.substr(begin, kCaretWindow);
  }
  std::string shown;
  std::string marker;
  renderLine(line, col - std::min(col, begin), shown, marker);
  out << (begin > 0 ? "..." : "") << shown << (cutEnd ? "..." : "") << '\n';
  out << (begin > 0 ? "   " : "") << marker << (color ? "\x1b[1;32m^\x1b[0m" : "^") << '\n';
}

void printOne(std::ostream& out, const SourceManager& sources, SourceLoc loc, Severity severity,
              const std::string& message, std::string_view id, const TextOptions& options) {
  std::string where = formatLocation(sources, loc);
  if (options.color) out << "\x1b[1m";
  if (!where.empty()) out << where << ": ";
  if (options.color) out << colorOf(severity);
  out << severityName(severity) << ": ";
  if (options.color) out << "\x1b[0m\x1b[1m";
  out << message;
  if (!id.empty()) out << " [" << id << ']';
  if (options.color) out << "\x1b[0m";
  out << '\n';
  if (options.caret) printCaret(out, sources, loc, options.color);
}

// File names and messages may hold bytes that are not UTF-8 (paths on Linux are bytes): they
// are replaced rather than failing the whole output.
std::string dumpJson(const nlohmann::json& doc) {
  return doc.dump(2, ' ', false, nlohmann::json::error_handler_t::replace);
}

nlohmann::json locationJson(const SourceManager& sources, SourceLoc loc) {
  nlohmann::json j = nlohmann::json::object();
  if (!loc.valid()) return j;
  j["file"] = sources.path(loc.file);
  if (loc.hasLine()) {
    j["line"] = loc.line;
    j["column"] = loc.column;
  }
  return j;
}

nlohmann::json sarifLocation(const SourceManager& sources, SourceLoc loc,
                             const std::string* message) {
  nlohmann::json physical;
  physical["artifactLocation"]["uri"] = sources.path(loc.file);
  if (loc.hasLine()) {
    physical["region"]["startLine"] = loc.line;
    if (loc.column != 0) physical["region"]["startColumn"] = loc.column;
  }
  nlohmann::json j;
  j["physicalLocation"] = physical;
  if (message != nullptr) j["message"]["text"] = *message;
  return j;
}

}  // namespace

std::string formatLocation(const SourceManager& sources, SourceLoc loc) {
  if (!loc.valid()) return {};
  std::string s = sources.path(loc.file);
  if (loc.hasLine()) {
    s += ':' + std::to_string(loc.line);
    if (loc.column != 0) s += ':' + std::to_string(loc.column);
  }
  return s;
}

void printText(std::ostream& out, const DiagnosticEngine& engine, const TextOptions& options) {
  const SourceManager& sources = engine.sources();
  for (const Diagnostic* d : engine.sorted()) {
    printOne(out, sources, d->loc, d->severity, d->message, ruleInfo(d->rule).id, options);
    for (const DiagnosticNote& n : d->notes) {
      printOne(out, sources, n.loc, Severity::Note, n.message, {}, options);
    }
  }
  if (!options.summary) return;
  std::size_t errors = engine.errorCount();
  std::size_t warnings = engine.warningCount();
  if (errors == 0 && warnings == 0) return;
  out << "scc: ";
  if (errors != 0) out << errors << (errors == 1 ? " error" : " errors");
  if (errors != 0 && warnings != 0) out << ", ";
  if (warnings != 0) out << warnings << (warnings == 1 ? " warning" : " warnings");
  out << '\n';
}

void printJson(std::ostream& out, const DiagnosticEngine& engine) {
  const SourceManager& sources = engine.sources();
  nlohmann::json list = nlohmann::json::array();
  for (const Diagnostic* d : engine.sorted()) {
    nlohmann::json j = locationJson(sources, d->loc);
    j["severity"] = severityName(d->severity);
    j["message"] = d->message;
    j["rule"] = ruleInfo(d->rule).id;
    j["ruleName"] = ruleInfo(d->rule).name;
    nlohmann::json notes = nlohmann::json::array();
    for (const DiagnosticNote& n : d->notes) {
      nlohmann::json jn = locationJson(sources, n.loc);
      jn["message"] = n.message;
      notes.push_back(std::move(jn));
    }
    j["notes"] = std::move(notes);
    list.push_back(std::move(j));
  }
  nlohmann::json doc;
  doc["diagnostics"] = std::move(list);
  doc["errors"] = engine.errorCount();
  doc["warnings"] = engine.warningCount();
  out << dumpJson(doc) << '\n';
}

void printSarif(std::ostream& out, const DiagnosticEngine& engine, const std::string& toolVersion) {
  const SourceManager& sources = engine.sources();
  nlohmann::json rules = nlohmann::json::array();
  for (const RuleInfo& info : allRules()) {
    nlohmann::json r;
    r["id"] = info.id;
    r["name"] = info.name;
    r["shortDescription"]["text"] = info.summary;
    r["defaultConfiguration"]["level"] = severityName(info.severity);
    rules.push_back(std::move(r));
  }
  nlohmann::json results = nlohmann::json::array();
  for (const Diagnostic* d : engine.sorted()) {
    nlohmann::json r;
    r["ruleId"] = ruleInfo(d->rule).id;
    r["ruleIndex"] = static_cast<int>(d->rule);
    r["level"] = severityName(d->severity);
    r["message"]["text"] = d->message;
    r["locations"] = nlohmann::json::array();
    if (d->loc.valid()) r["locations"].push_back(sarifLocation(sources, d->loc, nullptr));
    nlohmann::json related = nlohmann::json::array();
    for (const DiagnosticNote& n : d->notes) {
      if (n.loc.valid()) {
        related.push_back(sarifLocation(sources, n.loc, &n.message));
      } else {
        r["message"]["text"] = r["message"]["text"].get<std::string>() + " (" + n.message + ")";
      }
    }
    if (!related.empty()) r["relatedLocations"] = std::move(related);
    results.push_back(std::move(r));
  }
  nlohmann::json run;
  run["tool"]["driver"]["name"] = "scc";
  run["tool"]["driver"]["version"] = toolVersion;
  run["tool"]["driver"]["rules"] = std::move(rules);
  run["results"] = std::move(results);
  nlohmann::json doc;
  doc["$schema"] = "https://json.schemastore.org/sarif-2.1.0.json";
  doc["version"] = "2.1.0";
  doc["runs"] = nlohmann::json::array({std::move(run)});
  out << dumpJson(doc) << '\n';
}

}  // namespace scc

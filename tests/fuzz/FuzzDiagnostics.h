#pragma once
// Properties of the diagnostics the reading and validating targets collect: each points into
// its file, and every printer (text, JSON, SARIF) takes them. A failed property aborts.
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "FuzzChecks.h"
#include "scc/support/DiagnosticEngine.h"
#include "scc/support/DiagnosticPrinter.h"
#include "scc/support/SourceManager.h"

namespace scc::fuzz {

// A diagnostic points into its file: a line that exists, a column on that line (or just past
// its end, as for a file that ends early).
inline void checkLocation(const SourceManager& sources, SourceLoc loc, const std::string& message) {
  if (!loc.valid() || !loc.hasLine()) return;
  if (loc.file >= sources.fileCount())
    violated("a diagnostic names a file that was never added", message);
  SourceLoc end = sources.locationOf(loc.file, sources.contents(loc.file).size());
  if (loc.line > end.line) {
    violated("a diagnostic points past the last line of its file",
             sources.path(loc.file) + ":" + std::to_string(loc.line) + ": " + message);
  }
  // Measured on the line as it is in the file: lineText() drops trailing '\r's, which libxml2
  // counts as columns (a lone '\r' does not end a line for it either).
  std::string_view all = sources.contents(loc.file);
  std::string_view line = sources.lineText(loc.file, loc.line);
  std::size_t begin = line.empty() && line.data() == nullptr
                          ? all.size()
                          : static_cast<std::size_t>(line.data() - all.data());
  std::size_t newline = all.find('\n', begin);
  std::size_t length = (newline == std::string_view::npos ? all.size() : newline) - begin;
  if (loc.column > length + 2) {
    violated("a diagnostic points past the end of its line",
             sources.path(loc.file) + ":" + std::to_string(loc.line) + ":" +
                 std::to_string(loc.column) + ": " + message);
  }
}

inline void checkLocations(const DiagnosticEngine& diags) {
  for (const Diagnostic& d : diags.all()) {
    checkLocation(diags.sources(), d.loc, d.message);
    for (const DiagnosticNote& n : d.notes)
      checkLocation(diags.sources(), n.loc, n.message);
  }
}

// Prints as scc validate would; `json` adds colour and JSON, `sarif` SARIF (each must parse).
// SARIF costs more than reading and validating a small package (it carries the rule catalogue),
// so the targets ask for it on a few inputs only.
inline void printAll(const DiagnosticEngine& diags, bool json, bool sarif = false) {
  std::ostringstream text;
  TextOptions options;
  printText(text, diags, options);
  if (json) {
    options.color = true;
    options.caret = false;
    printText(text, diags, options);
    std::ostringstream out;
    printJson(out, diags);
    if (!nlohmann::json::accept(out.str()))
      violated("--diagnostics-format=json printed invalid JSON", out.str());
  }
  if (sarif) {
    std::ostringstream out;
    printSarif(out, diags, SCC_VERSION);
    if (!nlohmann::json::accept(out.str()))
      violated("--diagnostics-format=sarif printed invalid JSON", out.str());
  }
}

}  // namespace scc::fuzz

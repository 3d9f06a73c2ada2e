#pragma once
// Renders collected diagnostics as compiler-style text, JSON or SARIF 2.1.0.
#include <iosfwd>
#include <string>

#include "scc/support/DiagnosticEngine.h"

namespace scc {

enum class DiagnosticFormat { Text, Json, Sarif };

struct TextOptions {
  bool color = false;
  bool caret = true;    // show the source line with a caret under the column
  bool summary = true;  // "scc: 2 errors, 1 warning" at the end
};

void printText(std::ostream& out, const DiagnosticEngine& engine, const TextOptions& options);
void printJson(std::ostream& out, const DiagnosticEngine& engine);
void printSarif(std::ostream& out, const DiagnosticEngine& engine, const std::string& toolVersion);

// One location as text: "path:line:col", "path" or "" for an invalid location.
[[nodiscard]] std::string formatLocation(const SourceManager& sources, SourceLoc loc);

}  // namespace scc

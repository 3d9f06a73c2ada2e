#pragma once
// One diagnostic: `path:line:col: severity: message [SCCnnnn]`, with notes that point at the
// other locations involved.
#include <string>
#include <vector>

#include "scc/support/Rule.h"
#include "scc/support/SourceLocation.h"

namespace scc {

struct DiagnosticNote {
  SourceLoc loc;  // may be invalid: a note about no particular place
  std::string message;
};

struct Diagnostic {
  Rule rule{};
  Severity severity = Severity::Error;
  SourceLoc loc;
  std::string message;
  std::vector<DiagnosticNote> notes;

  Diagnostic& note(SourceLoc where, std::string text) {
    notes.push_back({where, std::move(text)});
    return *this;
  }
  Diagnostic& note(std::string text) { return note(SourceLoc{}, std::move(text)); }
};

}  // namespace scc

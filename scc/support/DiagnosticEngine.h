#pragma once
// Collects diagnostics from every stage. Severity can be overridden per rule (for example
// --unresolved=warn) and warnings can be promoted to errors (-Werror).
#include <deque>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "scc/support/Diagnostic.h"
#include "scc/support/SourceManager.h"

namespace scc {

class DiagnosticEngine {
 public:
  explicit DiagnosticEngine(const SourceManager& sources) : sources_(sources) {}

  // Reports with the rule's default severity (after overrides). The returned reference stays
  // valid while other diagnostics are reported; use it to attach notes.
  Diagnostic& report(Rule rule, SourceLoc loc, std::string message);

  // Moves diagnostics [first, last) of `other`, in their report order, to the end of this
  // engine, as if they had been reported here (the severity is this engine's for the rule).
  // Lets work done on other threads report into an engine of its own and be replayed in a
  // fixed order; `other` keeps moved-from entries.
  void takeFrom(DiagnosticEngine& other, std::size_t first, std::size_t last);
  // The number of diagnostics reported so far.
  [[nodiscard]] std::size_t size() const;

  void overrideSeverity(Rule rule, Severity severity);
  void setWarningsAsErrors(bool on) { warningsAsErrors_ = on; }

  [[nodiscard]] std::size_t errorCount() const;
  [[nodiscard]] std::size_t warningCount() const;
  [[nodiscard]] bool hasErrors() const { return errorCount() != 0; }

  // The diagnostics in a stable order: by file path, line, column, then report order.
  [[nodiscard]] std::vector<const Diagnostic*> sorted() const;
  [[nodiscard]] const std::deque<Diagnostic>& all() const { return diagnostics_; }
  [[nodiscard]] const SourceManager& sources() const { return sources_; }

 private:
  [[nodiscard]] Severity effectiveSeverity(Rule rule) const;

  const SourceManager& sources_;
  mutable std::mutex mutex_;
  std::deque<Diagnostic> diagnostics_;
  std::map<Rule, Severity> overrides_;
  bool warningsAsErrors_ = false;
};

}  // namespace scc

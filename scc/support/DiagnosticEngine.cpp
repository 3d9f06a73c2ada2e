#include "scc/support/DiagnosticEngine.h"

#include <algorithm>
#include <tuple>

namespace scc {

Severity DiagnosticEngine::effectiveSeverity(Rule rule) const {
  auto it = overrides_.find(rule);
  Severity s = it != overrides_.end() ? it->second : ruleInfo(rule).severity;
  if (warningsAsErrors_ && s == Severity::Warning) s = Severity::Error;
  return s;
}

Diagnostic& DiagnosticEngine::report(Rule rule, SourceLoc loc, std::string message) {
  std::lock_guard lock(mutex_);
  Diagnostic& d = diagnostics_.emplace_back();
  d.rule = rule;
  d.severity = effectiveSeverity(rule);
  d.loc = loc;
  d.message = std::move(message);
  return d;
}

void DiagnosticEngine::takeFrom(DiagnosticEngine& other, std::size_t first, std::size_t last) {
  if (&other == this || first >= last) return;
  std::scoped_lock lock(mutex_, other.mutex_);
  last = std::min(last, other.diagnostics_.size());
  for (std::size_t i = first; i < last; ++i) {
    Diagnostic& d = diagnostics_.emplace_back(std::move(other.diagnostics_[i]));
    d.severity = effectiveSeverity(d.rule);
  }
}

std::size_t DiagnosticEngine::size() const {
  std::lock_guard lock(mutex_);
  return diagnostics_.size();
}

void DiagnosticEngine::overrideSeverity(Rule rule, Severity severity) {
  std::lock_guard lock(mutex_);
  overrides_[rule] = severity;
}

std::size_t DiagnosticEngine::errorCount() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(diagnostics_.begin(), diagnostics_.end(),
                    [](const Diagnostic& d) { return d.severity == Severity::Error; }));
}

std::size_t DiagnosticEngine::warningCount() const {
  std::lock_guard lock(mutex_);
  return static_cast<std::size_t>(
      std::count_if(diagnostics_.begin(), diagnostics_.end(),
                    [](const Diagnostic& d) { return d.severity == Severity::Warning; }));
}

std::vector<const Diagnostic*> DiagnosticEngine::sorted() const {
  std::lock_guard lock(mutex_);
  std::vector<const Diagnostic*> out;
  out.reserve(diagnostics_.size());
  for (const Diagnostic& d : diagnostics_)
    out.push_back(&d);
  std::stable_sort(out.begin(), out.end(), [this](const Diagnostic* a, const Diagnostic* b) {
    const std::string& pa = a->loc.valid() ? sources_.path(a->loc.file) : std::string();
    const std::string& pb = b->loc.valid() ? sources_.path(b->loc.file) : std::string();
    return std::tie(pa, a->loc.line, a->loc.column) < std::tie(pb, b->loc.line, b->loc.column);
  });
  return out;
}

}  // namespace scc

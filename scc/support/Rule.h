#pragma once
// Stable identities of diagnostics (see Rules.def).
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace scc {

enum class Severity : std::uint8_t { Note, Warning, Error };

enum class Rule : std::uint16_t {
#define SCC_RULE(e, id, name, sev, summary) e,
#include "scc/support/Rules.def"
#undef SCC_RULE
};

struct RuleInfo {
  Rule rule;
  std::string_view id;       // "SCC1101"
  std::string_view name;     // "localstate-unresolved"
  Severity severity;         // default severity
  std::string_view summary;  // one line
};

[[nodiscard]] const RuleInfo& ruleInfo(Rule rule);
[[nodiscard]] std::span<const RuleInfo> allRules();
[[nodiscard]] std::optional<Rule> findRule(std::string_view idOrName);
[[nodiscard]] std::string_view severityName(Severity s);

}  // namespace scc

#include "scc/support/Rule.h"

#include <array>

namespace scc {
namespace {

constexpr std::array kRules = {
#define SCC_RULE(e, id, name, sev, summary) RuleInfo{Rule::e, id, name, Severity::sev, summary},
#include "scc/support/Rules.def"
#undef SCC_RULE
};

}  // namespace

const RuleInfo& ruleInfo(Rule rule) {
  return kRules[static_cast<std::size_t>(rule)];
}

std::span<const RuleInfo> allRules() {
  return kRules;
}

std::optional<Rule> findRule(std::string_view idOrName) {
  for (const RuleInfo& info : kRules) {
    if (info.id == idOrName || info.name == idOrName) return info.rule;
  }
  return std::nullopt;
}

std::string_view severityName(Severity s) {
  switch (s) {
    case Severity::Note:
      return "note";
    case Severity::Warning:
      return "warning";
    case Severity::Error:
      return "error";
  }
  return "error";
}

}  // namespace scc

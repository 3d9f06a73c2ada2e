// Every way into a substate maps its required inputs (SCC1305, SCC1111).
#include <algorithm>

#include "scc/check/CheckContext.h"
#include "scc/support/Text.h"

namespace scc::check {
namespace {

// One way into a substate: the StartState or a transition, with its mappings.
struct WayIn {
  SourceLoc loc;
  const model::Transition* transition;  // null: the StartState
  const model::ParameterMappingList* mappings;

  [[nodiscard]] std::string label() const {
    if (transition == nullptr) return "the StartState";
    return "the transition from '" + transition->from + "' on '" + transition->eventName + "'";
  }
};

bool maps(const model::ParameterMappingList& list, std::string_view input) {
  return std::any_of(list.begin(), list.end(),
                     [&](const model::ParameterMapping& m) { return m.to == input; });
}

// The profiles (of `checks`) for which `p` has no default, its own or inherited.
std::vector<std::string> profilesWithoutDefault(
    const std::vector<CheckContext::ProfileCheck>& checks, const model::Parameter& p) {
  std::vector<std::string> out;
  bool general =
      std::any_of(p.defaults.begin(), p.defaults.end(), [](const auto& d) { return !d.profile; });
  if (general) return out;
  for (const CheckContext::ProfileCheck& c : checks) {
    bool covered =
        std::any_of(p.defaults.begin(), p.defaults.end(), [&](const model::DefaultValue& d) {
          return std::find(c.lineage.begin(), c.lineage.end(), *d.profile) != c.lineage.end();
        });
    if (!covered) out.push_back(c.profile);
  }
  return out;
}

std::string profileList(const std::vector<std::string>& profiles) {
  constexpr std::size_t kShown = 4;
  std::vector<std::string> shown(
      profiles.begin(),
      profiles.begin() + static_cast<std::ptrdiff_t>(std::min(kShown, profiles.size())));
  std::string s = profiles.size() == 1 ? "profile " : "profiles ";
  if (profiles.size() <= kShown) return s + quotedList(shown);
  // "'A', 'B', 'C', 'D' and 2 more": one "and" only.
  for (const std::string& p : shown)
    s += "'" + p + "', ";
  s.resize(s.size() - 2);
  return s + " and " + std::to_string(profiles.size() - kShown) + " more";
}

}  // namespace

void checkRequiredInputs(CheckContext& ctx, const StateUnderCheck& s) {
  const model::State& state = s.state;
  for (const model::Substate& sub : state.substates) {
    std::vector<WayIn> ways;
    if (state.startState && state.startState->substateName == sub.name) {
      ways.push_back({state.startState->loc, nullptr, &state.startState->mappings});
    }
    for (const model::Transition& t : state.transitions) {
      if (t.to == sub.name) ways.push_back({t.loc, &t, &t.mappings});
    }
    if (sub.kind == model::SubstateKind::DynamicRemote) {
      for (const WayIn& way : ways) {
        // One diagnostic per way in: both inputs are usually missing together.
        std::vector<std::string> missing;
        for (std::string_view input : {"proxyName", "stateName"}) {
          if (!maps(*way.mappings, input)) missing.emplace_back(input);
        }
        if (missing.empty()) continue;
        ctx.report(Rule::DynamicRemoteInputs, way.loc,
                   "DynamicRemoteState '" + sub.name + "' is entered by " + way.label() +
                       " without " + (missing.size() == 1 ? "a mapping for " : "mappings for ") +
                       quotedList(missing))
            .note(
                "a DynamicRemoteState needs the string inputs 'proxyName' and 'stateName' to "
                "choose its state");
      }
      continue;
    }
    const model::State* target = ctx.targetState(s.group, sub);
    if (target == nullptr) continue;
    const std::vector<CheckContext::ProfileCheck>& checks =
        ctx.profilesToCheck(s.group, ctx.resolved(s.group, sub).target.group);
    for (const model::Parameter& input : target->inputs) {
      if (input.isOptional()) continue;
      // Only an input that some way in leaves unmapped needs its defaults looked at.
      bool mappedEverywhere = std::all_of(ways.begin(), ways.end(), [&](const WayIn& way) {
        return maps(*way.mappings, input.name);
      });
      if (mappedEverywhere) continue;
      std::vector<std::string> missing = profilesWithoutDefault(checks, input);
      if (missing.empty()) continue;
      for (const WayIn& way : ways) {
        if (maps(*way.mappings, input.name)) continue;
        std::string why = input.defaults.empty() ? "has no default"
                                                 : "has no default for " + profileList(missing);
        ctx.report(Rule::InputUnmapped, way.loc,
                   "required input '" + input.name + "' of substate '" + sub.name + "' (state '" +
                       target->name + "') is not mapped by " + way.label() + " and " + why)
            .note(ctx.attr(input.loc, "name"), "'" + input.name +
                                                   "' is declared here; map it, give it a default, "
                                                   "or make it optional=\"yes\"");
      }
    }
  }
}

}  // namespace scc::check

#pragma once
// Internal to scc/check: what every rule needs, and the per-rule entry points.
#include <map>
#include <string>
#include <vector>

#include "scc/check/Validator.h"
#include "scc/resolve/Resolver.h"

namespace scc::check {

// A state being checked, with the group that lists it.
struct StateUnderCheck {
  const model::Group& group;
  const model::StateEntry& entry;
  const model::State& state;
};

class CheckContext {
public:
  CheckContext(const resolve::Workspace& ws, const ValidateOptions& options);

  const resolve::Workspace& ws;
  const ValidateOptions& options;
  DiagnosticEngine& diags;
  const SourceManager& sources;

  Diagnostic& report(Rule rule, SourceLoc loc, std::string message) {
    return diags.report(rule, loc, std::move(message));
  }
  [[nodiscard]] SourceLoc attr(SourceLoc element, std::string_view name) const {
    return sources.attributeLoc(element, name);
  }
  // The location `offset` bytes into the value of attribute `name` (for errors inside JSON or
  // condition expressions written on one line).
  [[nodiscard]] SourceLoc attrOffset(SourceLoc element, std::string_view name, std::size_t offset) const;

  // The resolution of a substate of a state of `group` (cached).
  const resolve::ResolvedSubstate& resolved(const model::Group& group, const model::Substate& sub);
  // The state a substate instantiates, or null (end state, dynamic, unresolved).
  const model::State* targetState(const model::Group& group, const model::Substate& sub);
  // The profiles to check defaults for: --profile, or every profile of the tree.
  [[nodiscard]] const std::vector<std::string>& profilesToCheck() const { return profiles_; }
  // For each of profilesToCheck(), in the same order: the profile, its parent, ..., Root (just
  // the profile if the tree does not know it). Computed once.
  [[nodiscard]] const std::vector<std::vector<std::string>>& lineagesToCheck() const { return lineages_; }

private:
  std::map<const model::Substate*, resolve::ResolvedSubstate> cache_;
  std::vector<std::string> profiles_;
  std::vector<std::vector<std::string>> lineages_;
};

// "int", "Map(float)", or the text as written when the type is unknown.
std::string typeLabel(const model::Parameter& p);

// Rule families, one file each.
void checkGroupFiles(CheckContext& ctx, const model::Group& group);
void checkProxies(CheckContext& ctx, const model::Group& group);
void checkUuids(CheckContext& ctx, const std::vector<const model::Group*>& groups);
void checkParameters(CheckContext& ctx, const StateUnderCheck& s);
void checkSubstates(CheckContext& ctx, const StateUnderCheck& s);
void checkTransitions(CheckContext& ctx, const StateUnderCheck& s);
void checkMappings(CheckContext& ctx, const StateUnderCheck& s);
void checkRequiredInputs(CheckContext& ctx, const StateUnderCheck& s);
void checkReachability(CheckContext& ctx, const StateUnderCheck& s);
void checkExtensions(CheckContext& ctx, const StateUnderCheck& s);
void checkRecursion(CheckContext& ctx, const std::vector<const model::Group*>& groups);

}  // namespace scc::check

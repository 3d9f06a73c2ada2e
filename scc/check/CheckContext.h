#pragma once
// Internal to scc/check: what every rule needs, and the per-rule entry points.
#include <map>
#include <set>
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
  [[nodiscard]] SourceLoc attrOffset(SourceLoc element, std::string_view name,
                                     std::size_t offset) const;

  // The resolution of a substate of a state of `group` (cached).
  const resolve::ResolvedSubstate& resolved(const model::Group& group, const model::Substate& sub);
  // The state a substate instantiates, or null (end state, dynamic, unresolved).
  const model::State* targetState(const model::Group& group, const model::Substate& sub);
  // A profile a required input must have a value for, with its lineage (the profile, its
  // parent, ..., Root; just the profile if the tree does not know it).
  struct ProfileCheck {
    std::string profile;
    std::vector<std::string> lineage;
  };
  // The profiles to check the required inputs of a substate of a state of `owner` for, whose
  // target state is in `targetGroup` (may be null). With --profile: that one. Otherwise the
  // profiles the chart was written for: those that the defaults and configurations of the two
  // groups name, with their descendants in the profile tree (tree order), or Root when they name
  // none. So a chart complete for the profiles it was written for is clean (as in the ArmarX
  // editor), and one that misses a value for one of them is not. Cached.
  const std::vector<ProfileCheck>& profilesToCheck(const model::Group& owner,
                                                   const model::Group* targetGroup);

 private:
  // The profiles a group's parameter defaults and configurations name (cached).
  const std::set<std::string>& namedProfiles(const model::Group& group);
  [[nodiscard]] ProfileCheck check(const std::string& profile) const;

  std::map<const model::Substate*, resolve::ResolvedSubstate> cache_;
  std::map<const model::Group*, std::set<std::string>> named_;
  std::map<std::pair<const model::Group*, const model::Group*>, std::vector<ProfileCheck>> checks_;
  std::vector<ProfileCheck> only_;  // --profile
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

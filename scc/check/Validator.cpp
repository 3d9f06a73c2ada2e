#include "scc/check/Validator.h"

#include <algorithm>

#include "scc/check/CheckContext.h"
#include "scc/support/Text.h"

namespace scc::check {

CheckContext::CheckContext(const resolve::Workspace& w, const ValidateOptions& o)
    : ws(w), options(o), diags(w.diagnostics()), sources(w.sources()) {
  if (options.profile) only_.push_back(check(*options.profile));
}

CheckContext::ProfileCheck CheckContext::check(const std::string& profile) const {
  ProfileCheck c{profile, ws.profiles().lineage(profile)};
  if (c.lineage.empty()) c.lineage.push_back(profile);
  return c;
}

const std::set<std::string>& CheckContext::namedProfiles(const model::Group& group) {
  auto [it, inserted] = named_.try_emplace(&group);
  if (!inserted) return it->second;
  std::set<std::string>& named = it->second;
  for (const model::Configuration& c : group.configurations)
    named.insert(c.profileName);
  for (const model::StateEntry& entry : group.states) {
    if (!entry.state) continue;
    for (const auto* params : {&entry.state->inputs, &entry.state->locals, &entry.state->outputs}) {
      for (const model::Parameter& p : *params) {
        for (const model::DefaultValue& d : p.defaults) {
          if (d.profile) named.insert(*d.profile);
        }
      }
    }
  }
  return named;
}

const std::vector<CheckContext::ProfileCheck>& CheckContext::profilesToCheck(
    const model::Group& owner, const model::Group* targetGroup) {
  if (options.profile) return only_;
  auto [it, inserted] = checks_.try_emplace({&owner, targetGroup});
  if (!inserted) return it->second;
  std::set<std::string> named = namedProfiles(owner);
  if (targetGroup != nullptr) {
    const std::set<std::string>& more = namedProfiles(*targetGroup);
    named.insert(more.begin(), more.end());
  }
  // The named profiles and their descendants (a profile whose lineage holds a named one), in
  // tree order; named ones the tree does not know after them (SCC1307 warns about those).
  std::vector<ProfileCheck>& out = it->second;
  for (const std::string& name : ws.profiles().names()) {
    ProfileCheck c = check(name);
    if (std::any_of(c.lineage.begin(), c.lineage.end(),
                    [&](const std::string& l) { return named.count(l) != 0; }))
      out.push_back(std::move(c));
  }
  for (const std::string& name : named) {
    if (ws.profiles().find(name) == nullptr) out.push_back(check(name));
  }
  if (out.empty()) out.push_back(check(std::string(model::ProfileTree::kRoot)));
  return out;
}

SourceLoc CheckContext::attrOffset(SourceLoc element, std::string_view name,
                                   std::size_t offset) const {
  SourceLoc loc = attr(element, name);
  if (loc.offset == element.offset) return loc;  // attribute not found
  // `offset` counts bytes of the value as the parser saw it; the file holds it escaped
  // (a condition's "&&" is written "&amp;&amp;"), so walk the raw text one character or one
  // entity reference at a time.
  std::string_view text = sources.contents(loc.file);
  char quote = loc.offset > 0 ? text[loc.offset - 1] : '"';
  std::size_t end = std::min(text.find(quote, loc.offset), text.size());
  std::size_t raw = loc.offset;
  for (std::size_t i = 0; i < offset && raw < end; ++i) {
    std::size_t semicolon = text[raw] == '&' ? text.find(';', raw) : std::string_view::npos;
    raw = semicolon < end ? semicolon + 1 : raw + 1;
  }
  return sources.locationOf(loc.file, raw);
}

const resolve::ResolvedSubstate& CheckContext::resolved(const model::Group& group,
                                                        const model::Substate& sub) {
  auto it = cache_.find(&sub);
  if (it == cache_.end()) it = cache_.emplace(&sub, resolve::resolveSubstate(ws, group, sub)).first;
  return it->second;
}

const model::State* CheckContext::targetState(const model::Group& group,
                                              const model::Substate& sub) {
  const resolve::ResolvedSubstate& r = resolved(group, sub);
  return r.status == resolve::ResolveStatus::Ok || r.status == resolve::ResolveStatus::NotPublic
             ? r.target.state()
             : nullptr;
}

std::string typeLabel(const model::Parameter& p) {
  model::Type t = p.parsedType();
  return t.valid() ? t.docName() : p.type;
}

void validate(const resolve::Workspace& ws, const std::vector<const model::Group*>& groups,
              const ValidateOptions& options) {
  CheckContext ctx(ws, options);
  if (options.profile && ws.profiles().find(*options.profile) == nullptr) {
    ctx.report(Rule::ProfileUnknown, SourceLoc{},
               "--profile '" + *options.profile +
                   "' is not defined by any profiles file on the package path" +
                   didYouMean(*options.profile, ws.profiles().names()));
    return;
  }
  if (options.generatedCodeOnly) {
    for (const model::Group* g : groups) {
      checkGroupFiles(ctx, *g);
      for (const model::StateEntry& e : g->states) {
        if (e.state) checkParameters(ctx, StateUnderCheck{*g, e, *e.state});
      }
    }
    return;
  }
  std::vector<const model::Group*> closure = resolve::dependencyClosure(ws, groups);
  checkUuids(ctx, closure);
  for (const model::Group* g : closure) {
    checkGroupFiles(ctx, *g);
    checkProxies(ctx, *g);
    for (const model::StateEntry& e : g->states) {
      if (!e.state) continue;
      StateUnderCheck s{*g, e, *e.state};
      checkParameters(ctx, s);
      checkSubstates(ctx, s);
      checkTransitions(ctx, s);
      checkMappings(ctx, s);
      checkRequiredInputs(ctx, s);
      checkReachability(ctx, s);
      checkExtensions(ctx, s);
    }
  }
  checkRecursion(ctx, closure);
}

}  // namespace scc::check

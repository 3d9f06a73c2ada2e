#include "scc/check/Validator.h"

#include <algorithm>

#include "scc/check/CheckContext.h"
#include "scc/support/Text.h"

namespace scc::check {

CheckContext::CheckContext(const resolve::Workspace& w, const ValidateOptions& o)
    : ws(w), options(o), diags(w.diagnostics()), sources(w.sources()) {
  if (options.profile) {
    profiles_.push_back(*options.profile);
  } else {
    profiles_ = ws.profiles().names();
  }
  lineages_.reserve(profiles_.size());
  for (const std::string& profile : profiles_) {
    std::vector<std::string>& lineage = lineages_.emplace_back(ws.profiles().lineage(profile));
    if (lineage.empty()) lineage.push_back(profile);
  }
}

SourceLoc CheckContext::attrOffset(SourceLoc element, std::string_view name, std::size_t offset) const {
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

const resolve::ResolvedSubstate& CheckContext::resolved(const model::Group& group, const model::Substate& sub) {
  auto it = cache_.find(&sub);
  if (it == cache_.end()) it = cache_.emplace(&sub, resolve::resolveSubstate(ws, group, sub)).first;
  return it->second;
}

const model::State* CheckContext::targetState(const model::Group& group, const model::Substate& sub) {
  const resolve::ResolvedSubstate& r = resolved(group, sub);
  return r.status == resolve::ResolveStatus::Ok || r.status == resolve::ResolveStatus::NotPublic ? r.target.state()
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
               "--profile '" + *options.profile + "' is not defined by any profiles file on the package path" +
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

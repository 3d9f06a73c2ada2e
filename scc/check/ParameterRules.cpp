// Parameters, types, defaults and events of one state (SCC1309, SCC1501, SCC130[67], SCC1312,
// SCC1506).
#include <map>
#include <set>

#include "scc/check/CheckContext.h"
#include "scc/json/ValueCodec.h"
#include "scc/support/Text.h"

namespace scc::check {
namespace {

std::vector<std::string> knownTypeNames() {
  std::vector<std::string> names;
  for (int k = static_cast<int>(model::TypeKind::Bool);
       k <= static_cast<int>(model::TypeKind::DatafieldRef); ++k) {
    names.emplace_back(model::iceIdOf(static_cast<model::TypeKind>(k)));
    names.emplace_back(model::docNameOf(static_cast<model::TypeKind>(k)));
  }
  return names;
}

void checkDefaults(CheckContext& ctx, const model::State& state, const model::Parameter& p,
                   const model::Type& type) {
  std::map<std::string_view, const model::DefaultValue*> byProfile;
  for (const model::DefaultValue& d : p.defaults) {
    std::string_view profile = d.profile ? std::string_view(*d.profile) : std::string_view();
    if (auto [it, inserted] = byProfile.emplace(profile, &d); !inserted) {
      ctx.report(Rule::DefaultProfileDuplicate, ctx.attr(d.loc, "profile"),
                 "parameter '" + p.name + "' has a second default for " +
                     (profile.empty() ? std::string("all profiles")
                                      : "profile '" + std::string(profile) + "'"))
          .note(it->second->loc, "the first one is here");
    }
    if (d.profile && ctx.ws.profiles().find(*d.profile) == nullptr) {
      ctx.report(Rule::DefaultProfileUnknown, ctx.attr(d.loc, "profile"),
                 "default of '" + p.name + "' is for profile '" + *d.profile +
                     "', which no profiles file on the package path defines" +
                     didYouMean(*d.profile, ctx.ws.profiles().names()));
    }
    if (!type.valid()) continue;
    // Most defaults are well-formed: the fast check proves that without decoding; the decoder
    // sees the rest and gives the verdict and the message.
    if (json::knownValidArmarXValue(d.value, type)) continue;
    auto value = json::parseArmarXValue(d.value, type);
    if (!value) {
      ctx.report(Rule::DefaultInvalid, ctx.attrOffset(d.loc, "value", value.error().offset),
                 "default of '" + p.name + "' (" + type.docName() + ") in state '" + state.name +
                     "' is invalid: " + value.error().message);
    }
  }
}

void checkParameterList(CheckContext& ctx, const model::State& state,
                        const std::vector<model::Parameter>& list, std::string_view listName) {
  static const std::vector<std::string> kTypeNames = knownTypeNames();
  std::map<std::string_view, const model::Parameter*> seen;
  for (const model::Parameter& p : list) {
    if (auto [it, inserted] = seen.emplace(p.name, &p); !inserted) {
      ctx.report(Rule::ParameterDuplicate, ctx.attr(p.loc, "name"),
                 std::string(listName) + " parameter '" + p.name +
                     "' is declared twice in state '" + state.name + "'")
          .note(ctx.attr(it->second->loc, "name"), "first declared here");
    }
    model::Type type = p.parsedType();
    if (!type.valid()) {
      ctx.report(Rule::TypeUnknown, ctx.attr(p.loc, "type"),
                 "parameter '" + p.name + "' has unknown type '" + p.type + "'" +
                     didYouMean(p.type, kTypeNames))
          .note(
              "types are the ArmarX ids (::armarx::IntVariantData, ...) or short names (int, "
              "Map(float), "
              "List(Vector3), ...); see scc-format(5)");
    }
    if (!ctx.options.generatedCodeOnly) checkDefaults(ctx, state, p, type);
  }
}

}  // namespace

void checkParameters(CheckContext& ctx, const StateUnderCheck& s) {
  checkParameterList(ctx, s.state, s.state.inputs, "input");
  checkParameterList(ctx, s.state, s.state.outputs, "output");
  checkParameterList(ctx, s.state, s.state.locals, "local");
  std::map<std::string_view, const model::Event*> events;
  for (const model::Event& e : s.state.events) {
    if (auto [it, inserted] = events.emplace(e.name, &e); !inserted) {
      ctx.report(Rule::EventDuplicate, ctx.attr(e.loc, "name"),
                 "event '" + e.name + "' is declared twice in state '" + s.state.name + "'")
          .note(ctx.attr(it->second->loc, "name"), "first declared here");
    }
  }
}

}  // namespace scc::check

// Parameter mappings of start states and transitions (SCC130[1-4], SCC1308, SCC131[0134]).
#include <algorithm>
#include <map>

#include "scc/check/CheckContext.h"
#include "scc/json/ValueCodec.h"
#include "scc/model/ConditionExpression.h"
#include "scc/model/Conversion.h"
#include "scc/support/Text.h"

namespace scc::check {
namespace {

enum class ListKind { StartState, Into, ToParentsLocal, ToParentsOutput };

std::string_view listName(ListKind k) {
  switch (k) {
    case ListKind::StartState:
      return "the StartState's ParameterMappings";
    case ListKind::Into:
      return "ParameterMappings";
    case ListKind::ToParentsLocal:
      return "ParameterMappingsToParentsLocal";
    case ListKind::ToParentsOutput:
      return "ParameterMappingsToParentsOutput";
  }
  return "ParameterMappings";
}

bool allowed(ListKind list, model::SourceType t) {
  using model::SourceType;
  switch (list) {
    case ListKind::Into:
      return t != SourceType::Unknown;
    case ListKind::StartState:
      return t == SourceType::Parent || t == SourceType::Value || t == SourceType::DataField;
    case ListKind::ToParentsLocal:
    case ListKind::ToParentsOutput:
      return t == SourceType::Parent || t == SourceType::Output;
  }
  return false;
}

std::vector<std::string> namesOf(const std::vector<model::Parameter>& a,
                                 const std::vector<model::Parameter>* b = nullptr) {
  std::vector<std::string> out;
  for (const auto& p : a)
    out.push_back(p.name);
  if (b != nullptr) {
    for (const auto& p : *b)
      out.push_back(p.name);
  }
  return out;
}

struct MappingScope {
  ListKind list;
  const model::Substate* source = nullptr;  // the substate a transition leaves
  const model::Substate* target = nullptr;  // the substate it enters (Into, StartState)
};

class MappingChecker {
 public:
  MappingChecker(CheckContext& ctx, const StateUnderCheck& s) : ctx_(ctx), s_(s) {}

  void checkList(const model::ParameterMappingList& mappings, const MappingScope& scope) {
    std::map<std::string_view, const model::ParameterMapping*> targets;
    for (const model::ParameterMapping& m : mappings) {
      if (auto [it, inserted] = targets.emplace(m.to, &m); !inserted) {
        ctx_.report(Rule::MappingTargetDuplicate, ctx_.attr(m.loc, "to"),
                    "'" + m.to + "' is set twice in " + std::string(listName(scope.list)) +
                        "; the last one wins")
            .note(ctx_.attr(it->second->loc, "to"), "first set here");
      }
      checkOne(m, scope);
    }
  }

 private:
  // The type of the mapping's source; invalid when it cannot be known here.
  model::Type sourceType(const model::ParameterMapping& m, const MappingScope& scope, bool& ok) {
    ok = true;
    const model::State& parent = s_.state;
    switch (m.sourceType()) {
      case model::SourceType::Parent: {
        const model::Parameter* p = parent.findParameter(model::ParameterKind::Input, m.from);
        if (p == nullptr) p = parent.findParameter(model::ParameterKind::Local, m.from);
        if (p == nullptr) {
          ok = false;
          ctx_.report(Rule::MappingSourceUnknown, ctx_.attr(m.loc, "from"),
                      "mapping source '" + m.from + "' is no input or local parameter of '" +
                          parent.name + "'" +
                          didYouMean(m.from, namesOf(parent.inputs, &parent.locals)));
          return {};
        }
        return p->parsedType();
      }
      case model::SourceType::Output: {
        if (scope.source == nullptr) return {};
        const model::State* src = ctx_.targetState(s_.group, *scope.source);
        if (src == nullptr) return {};
        const model::Parameter* p = src->findParameter(model::ParameterKind::Output, m.from);
        if (p == nullptr) {
          ok = false;
          ctx_.report(Rule::MappingSourceUnknown, ctx_.attr(m.loc, "from"),
                      "mapping source '" + m.from + "' is no output of substate '" +
                          scope.source->name + "' (state '" + src->name + "')" +
                          didYouMean(m.from, namesOf(src->outputs)));
          return {};
        }
        return p->parsedType();
      }
      case model::SourceType::DataField:
        if (!model::parseDatafieldName(m.from)) {
          ok = false;
          ctx_.report(Rule::DataFieldMalformed, ctx_.attr(m.loc, "from"),
                      "DataField source '" + m.from + "' is not Observer.channel.datafield");
        }
        return {};
      case model::SourceType::Event:
      case model::SourceType::Value:
      case model::SourceType::Unknown:
        return {};
    }
    return {};
  }

  // The target parameter; null when it cannot be known here (or was reported).
  const model::Parameter* targetParameter(const model::ParameterMapping& m,
                                          const MappingScope& scope) {
    const model::State& parent = s_.state;
    auto missing = [&](const std::string& where, const std::vector<std::string>& candidates) {
      ctx_.report(Rule::MappingTargetUnknown, ctx_.attr(m.loc, "to"),
                  "mapping target '" + m.to + "' is no " + where + didYouMean(m.to, candidates));
    };
    switch (scope.list) {
      case ListKind::ToParentsLocal: {
        const model::Parameter* p = parent.findParameter(model::ParameterKind::Local, m.to);
        if (p == nullptr)
          missing("local parameter of '" + parent.name + "'", namesOf(parent.locals));
        return p;
      }
      case ListKind::ToParentsOutput: {
        const model::Parameter* p = parent.findParameter(model::ParameterKind::Output, m.to);
        if (p == nullptr) missing("output of '" + parent.name + "'", namesOf(parent.outputs));
        return p;
      }
      case ListKind::Into:
      case ListKind::StartState:
        break;
    }
    if (scope.target == nullptr) return nullptr;
    if (scope.target->isEnd()) {
      ctx_.report(Rule::MappingTargetUnknown, ctx_.attr(m.loc, "to"),
                  "'" + scope.target->name + "' is an end state and has no inputs" +
                      endStateAdvice(m, scope));
      return nullptr;
    }
    const model::State* target = ctx_.targetState(s_.group, *scope.target);
    if (target == nullptr) return nullptr;  // dynamic (inputs pass through) or unresolved
    const model::Parameter* p = target->findParameter(model::ParameterKind::Input, m.to);
    if (p == nullptr) {
      missing("input of substate '" + scope.target->name + "' (state '" + target->name + "')",
              namesOf(target->inputs));
    }
    return p;
  }

  // What a mapping into an end state was probably meant to do: set a parameter of the parent,
  // which only a transition's ToParents lists can (a StartState has none).
  std::string endStateAdvice(const model::ParameterMapping& m, const MappingScope& scope) const {
    const model::State& parent = s_.state;
    if (scope.list == ListKind::Into &&
        parent.findParameter(model::ParameterKind::Output, m.to) != nullptr) {
      return "; to set output '" + m.to + "' of '" + parent.name +
             "', map it in ParameterMappingsToParentsOutput";
    }
    if (scope.list == ListKind::Into &&
        parent.findParameter(model::ParameterKind::Local, m.to) != nullptr) {
      return "; to set local parameter '" + m.to + "' of '" + parent.name +
             "', map it in ParameterMappingsToParentsLocal";
    }
    return "; remove the mapping to '" + m.to + "'";
  }

  void checkOne(const model::ParameterMapping& m, const MappingScope& scope) {
    model::SourceType st = m.sourceType();
    if (st == model::SourceType::Unknown) {
      static const std::vector<std::string> kSourceTypes = {"Parent", "Output", "Event", "Value",
                                                            "DataField"};
      ctx_.report(Rule::MappingSourceTypeInvalid, ctx_.attr(m.loc, "sourceType"),
                  "sourceType '" + m.sourceTypeText + "' is unknown" +
                      didYouMean(m.sourceTypeText, kSourceTypes) +
                      "; it is one of Parent, Output, Event, Value, DataField");
      return;
    }
    if (!allowed(scope.list, st)) {
      ctx_.report(Rule::MappingSourceTypeInvalid, ctx_.attr(m.loc, "sourceType"),
                  "sourceType '" + m.sourceTypeText + "' is not allowed in " +
                      std::string(listName(scope.list)));
      return;
    }
    bool sourceOk = true;
    model::Type from = sourceType(m, scope, sourceOk);
    const model::Parameter* to = targetParameter(m, scope);
    if (!sourceOk || to == nullptr) return;
    model::Type toType = to->parsedType();
    if (!toType.valid()) return;  // reported as SCC1501

    if (st == model::SourceType::Value) {
      if (!m.value) {
        ctx_.report(Rule::MappingValueInvalid, m.loc,
                    "a Value mapping needs a value='...' attribute with the JSON of the value");
        return;
      }
      auto v = json::parseAnyValue(*m.value, toType);
      if (!v) {
        ctx_.report(
            Rule::MappingValueInvalid, ctx_.attrOffset(m.loc, "value", v.error().offset),
            "value for '" + m.to + "' (" + toType.docName() + ") is invalid: " + v.error().message);
      }
      return;
    }
    if (!from.valid()) return;
    if (m.convert) {
      auto conversion = model::findConversion(*m.convert);
      if (!conversion) {
        std::vector<std::string> names;
        for (const auto& c : model::knownConversions())
          names.emplace_back(c.name);
        ctx_.report(Rule::ConversionUnknown, ctx_.attr(m.loc, "convert"),
                    "conversion '" + *m.convert + "' is unknown" + didYouMean(*m.convert, names))
            .note("the conversions are " + quotedList(names));
        return;
      }
      model::Type converted = model::convertedType(*conversion, from);
      if (converted != toType) {
        ctx_.report(Rule::MappingTypeMismatch, ctx_.attr(m.loc, "convert"),
                    "conversion '" + *m.convert + "' turns " + from.docName() + " into " +
                        (converted.valid() ? converted.docName() : std::string("nothing")) +
                        ", but '" + m.to + "' is " + toType.docName());
      }
      return;
    }
    if (from != toType) {
      auto& d = ctx_.report(Rule::MappingTypeMismatch, ctx_.attr(m.loc, "from"),
                            "mapping from '" + m.from + "' (" + from.docName() + ") to '" + m.to +
                                "' (" + toType.docName() + "): the types differ");
      for (const auto& c : model::knownConversions()) {
        if (model::convertedType(c.kind, from) == toType) {
          d.note("add convert=\"" + std::string(c.name) + "\" to convert " +
                 std::string(c.summary));
        }
      }
      d.note(ctx_.attr(to->loc, "name"), "'" + m.to + "' is declared here");
    }
  }

  CheckContext& ctx_;
  const StateUnderCheck& s_;
};

}  // namespace

void checkMappings(CheckContext& ctx, const StateUnderCheck& s) {
  MappingChecker checker(ctx, s);
  const model::State& state = s.state;
  if (state.startState) {
    checker.checkList(
        state.startState->mappings,
        {ListKind::StartState, nullptr, state.findSubstate(state.startState->substateName)});
  }
  for (const model::Transition& t : state.transitions) {
    const model::Substate* from = state.findSubstate(t.from);
    const model::Substate* to = t.to.empty() ? nullptr : state.findSubstate(t.to);
    checker.checkList(t.mappings, {ListKind::Into, from, to});
    checker.checkList(t.toParentsLocal, {ListKind::ToParentsLocal, from, nullptr});
    checker.checkList(t.toParentsOutput, {ListKind::ToParentsOutput, from, nullptr});
  }
}

}  // namespace scc::check

#include "scc/launch/ProgramBuilder.h"

#include <algorithm>
#include <charconv>
#include <map>
#include <set>
#include <sstream>

#include "scc/json/ValueCodec.h"
#include "scc/model/StateSignature.h"
#include "scc/resolve/Resolver.h"
#include "scc/support/Text.h"

namespace scc::launch {
// The builder speaks the runtime's vocabulary (StateSpec, ParamTable, ...) throughout.
using namespace scc::runtime;  // NOLINT(google-build-using-namespace)
namespace {

struct BuildError {
  std::string message;
};

class Builder {
 public:
  Builder(const resolve::Workspace& ws, const BuildOptions& options)
      : ws_(ws), options_(options), program_(std::make_shared<Program>()) {
    program_->setProfile(options.profile);
    lineage_ = ws.profiles().lineage(options.profile);
    if (lineage_.empty()) lineage_ = {options.profile};
  }

  std::shared_ptr<Program> build(const model::Group& group, std::string_view topName) {
    const model::StateEntry* entry = group.findStateByName(topName);
    if (entry == nullptr || !entry->state) {
      std::vector<std::string> names;
      for (const auto& e : group.states) {
        if (e.state) names.push_back(e.state->name);
      }
      throw BuildError{"group '" + group.name + "' has no state '" + std::string(topName) + "'" +
                       didYouMean(topName, names) + "; its states are " + quotedList(names)};
    }
    program_->setTop(&compile(group, *entry));
    for (auto& [key, spec] : specs_)
      markPlainLeaf(*spec);
    for (auto& [original, shell] : shells_)
      markPlainLeaf(*shell);
    for (auto& [key, spec] : specs_)
      markTransitionsBetweenPlainLeaves(*spec);
    return program_;
  }

 private:
  const GroupRuntime& groupRuntime(const model::Group& g) {
    auto it = groups_.find(&g);
    if (it != groups_.end()) return *it->second;
    GroupRuntime& gr = program_->addGroup();
    gr.name = g.name;
    gr.package = g.package;
    std::vector<std::string> rootFirst(lineage_.rbegin(), lineage_.rend());
    gr.properties = mergedProperties(g, rootFirst);
    for (const model::Proxy& p : g.proxies)
      gr.proxies.push_back(p.value);
    groups_.emplace(&g, &gr);
    return gr;
  }

  std::optional<Value> defaultFor(const model::Parameter& p, const model::Type& type,
                                  const StateSpec& owner) {
    const model::DefaultValue* chosen = nullptr;
    for (const std::string& profile : lineage_) {
      for (const model::DefaultValue& d : p.defaults) {
        if (d.profile && *d.profile == profile) chosen = &d;
      }
      if (chosen != nullptr) break;
    }
    if (chosen == nullptr) {
      for (const model::DefaultValue& d : p.defaults) {
        if (!d.profile) chosen = &d;
      }
    }
    if (chosen == nullptr) return std::nullopt;
    auto v = json::parseArmarXValue(chosen->value, type);
    if (!v)
      throw BuildError{"state '" + owner.name + "': default of '" + p.name +
                       "' is invalid: " + v.error().message};
    return std::move(*v);
  }

  void compileParams(const std::vector<model::Parameter>& params, ParamTable& table,
                     const StateSpec& owner) {
    for (const model::Parameter& p : params) {
      ParamSpec ps;
      ps.name = p.name;
      ps.type = p.parsedType();
      if (!ps.type.valid())
        throw BuildError{"state '" + owner.name + "': parameter '" + p.name + "' has unknown type"};
      ps.optional = p.isOptional();
      ps.defaultValue = defaultFor(p, ps.type, owner);
      table.params.push_back(std::move(ps));
    }
  }

  StateSpec& compile(const model::Group& group, const model::StateEntry& entry) {
    const model::State& state = *entry.state;
    auto key = std::make_pair(&group, state.uuid);
    if (auto it = specs_.find(key); it != specs_.end()) {
      if (inProgress_.contains(it->second)) {
        throw BuildError{"state '" + state.name +
                         "' contains itself (run scc validate for the cycle)"};
      }
      return *it->second;
    }
    StateSpec& spec = program_->addState();
    specs_.emplace(key, &spec);
    inProgress_.insert(&spec);
    spec.name = state.name;
    spec.uuid = state.uuid;
    spec.group = &groupRuntime(group);
    compileParams(state.inputs, spec.inputs, spec);
    compileParams(state.outputs, spec.outputs, spec);
    compileParams(state.locals, spec.locals, spec);
    for (const std::string& e : state.raisableEvents())
      spec.events.push_back(program_->internEvent(e));
    if (options_.registry != nullptr) {
      if (const StateClass* cls = options_.registry->find(group.name, state.name)) {
        if (!cls->signature.empty() && cls->signature != model::stateSignature(state)) {
          throw BuildError{"the C++ class of state '" + group.name + "::" + state.name +
                           "' was generated from another version of " + state.name +
                           ".xml; run scc generate and rebuild the group's plugin (generated: " +
                           cls->signature + "; XML now: " + model::stateSignature(state) + ")"};
        }
        spec.factory = cls->factory;
        spec.hasRun = cls->overridesRun;
      }
    }
    for (const model::Substate& sub : state.substates)
      spec.substates.push_back(compileSubstate(group, state, sub));
    declareDynamicParameters(state, spec);
    if (state.startState) {
      spec.start = indexOf(state, state.startState->substateName);
      const SubstateSpec& first = spec.substates[spec.start];
      spec.startCopies = compileCopies(state.startState->mappings, spec, nullptr,
                                       first.state != nullptr ? &first.state->inputs : nullptr);
      spec.startInputsProven = inputsProven(spec, first, spec.startCopies);
    }
    for (const model::Transition& t : state.transitions) {
      TransitionSpec ts;
      ts.from = indexOf(state, t.from);
      ts.to = indexOf(state, t.to);
      ts.event = program_->internEvent(t.eventName);
      const StateSpec* source = spec.substates[ts.from].state;
      const StateSpec* target = spec.substates[ts.to].state;
      ts.intoTarget =
          compileCopies(t.mappings, spec, source, target != nullptr ? &target->inputs : nullptr);
      ts.toLocal = compileCopies(t.toParentsLocal, spec, source, &spec.locals);
      ts.toOutput = compileCopies(t.toParentsOutput, spec, source, &spec.outputs);
      ts.targetInputsProven = inputsProven(spec, spec.substates[ts.to], ts.intoTarget);
      spec.substates[ts.from].outgoing.emplace_back(
          ts.event, static_cast<std::uint32_t>(spec.transitions.size()));
      spec.transitions.push_back(std::move(ts));
    }
    for (SubstateSpec& sub : spec.substates)
      std::sort(sub.outgoing.begin(), sub.outgoing.end());
    if (state.timeout) {
      std::uint32_t ms = 0;
      std::from_chars(state.timeout->ms.data(), state.timeout->ms.data() + state.timeout->ms.size(),
                      ms);
      spec.timeout = std::make_pair(program_->internEvent(state.timeout->event), ms);
    }
    for (const model::Condition& c : state.conditions) {
      auto term = model::parseConditionTerm(c.expression);
      if (!term)
        throw BuildError{"state '" + state.name +
                         "': condition does not parse: " + term.error().message};
      spec.conditions.push_back({program_->internEvent(c.event), c.expression, std::move(*term)});
    }
    inProgress_.erase(&spec);
    return spec;
  }

  std::uint32_t indexOf(const model::State& state, const std::string& name) {
    for (std::size_t k = 0; k < state.substates.size(); ++k) {
      if (state.substates[k].name == name) return static_cast<std::uint32_t>(k);
    }
    throw BuildError{"state '" + state.name + "' has no substate '" + name +
                     "' (run scc validate)"};
  }

  SubstateSpec compileSubstate(const model::Group& group, const model::State& state,
                               const model::Substate& sub) {
    SubstateSpec s;
    s.name = sub.name;
    resolve::ResolvedSubstate r = resolve::resolveSubstate(ws_, group, sub);
    switch (sub.kind) {
      case model::SubstateKind::End:
        s.kind = SubstateKind::End;
        s.endEvent = program_->internEvent(sub.event);
        return s;
      case model::SubstateKind::DynamicRemote:
        s.kind = SubstateKind::Dynamic;
        s.state = &dynamicShell(group, sub);
        return s;
      case model::SubstateKind::Local:
        s.kind = SubstateKind::Local;
        break;
      case model::SubstateKind::Remote:
        s.kind = SubstateKind::Remote;
        s.remoteGroup = r.groupName;
        break;
    }
    if (!r.ok()) {
      throw BuildError{"state '" + state.name + "': substate '" + sub.name +
                       "' does not resolve (run scc validate)"};
    }
    s.state = &compile(*r.target.group, *r.target.entry);
    return s;
  }

  StateSpec& dynamicShell(const model::Group& group, const model::Substate& sub) {
    StateSpec& shell = program_->addState();
    shell.name = sub.name;
    shell.group = &groupRuntime(group);
    shell.dynamic = true;
    for (const char* name : {"proxyName", "stateName"}) {
      shell.inputs.params.push_back(
          {name, model::Type::single(model::TypeKind::String), false, std::nullopt});
    }
    shell.events.push_back(kFailure);
    shells_.emplace(&shell, &shell);
    return shell;
  }

  static void declare(ParamTable& table, const std::string& name, const model::Type& type) {
    if (table.find(name) == kNone)
      table.params.push_back({name,
                              type.valid() ? type : model::Type::single(model::TypeKind::String),
                              true, std::nullopt});
  }

  // The type a mapping's source has, where the parent knows it (informational for shells).
  model::Type sourceTypeOf(const model::ParameterMapping& m, const StateSpec& parent,
                           const StateSpec* source) {
    auto typeIn = [&](const ParamTable& t) {
      std::uint32_t k = t.find(m.from);
      return k == kNone ? model::Type{} : t.params[k].type;
    };
    switch (m.sourceType()) {
      case model::SourceType::Parent: {
        model::Type t = typeIn(parent.inputs);
        return t.valid() ? t : typeIn(parent.locals);
      }
      case model::SourceType::Output:
        return source != nullptr ? typeIn(source->outputs) : model::Type{};
      case model::SourceType::Value: {
        std::string v(trim(m.value.value_or("")));
        if (v == "true" || v == "false") return model::Type::single(model::TypeKind::Bool);
        if (!v.empty() && v.front() == '"') return model::Type::single(model::TypeKind::String);
        if (!v.empty() && v.find_first_not_of("-0123456789") == std::string::npos)
          return model::Type::single(model::TypeKind::Int);
        if (!v.empty() && v.find_first_not_of("-+.eE0123456789") == std::string::npos)
          return model::Type::single(model::TypeKind::Double);
        return model::Type{};
      }
      default:
        return model::Type{};
    }
  }

  // Fills the shells of `state`'s DynamicRemoteStates from the mappings that touch them.
  void declareDynamicParameters(const model::State& state, StateSpec& spec) {
    auto shellAt = [&](std::uint32_t k) -> StateSpec* {
      const SubstateSpec& s = spec.substates[k];
      auto it = shells_.find(s.state);
      return it != shells_.end() ? it->second : nullptr;
    };
    if (state.startState) {
      if (StateSpec* shell = shellAt(indexOf(state, state.startState->substateName))) {
        for (const auto& m : state.startState->mappings)
          declare(shell->inputs, m.to, sourceTypeOf(m, spec, nullptr));
      }
    }
    for (const model::Transition& t : state.transitions) {
      const StateSpec* source = spec.substates[indexOf(state, t.from)].state;
      if (StateSpec* shell = shellAt(indexOf(state, t.to))) {
        for (const auto& m : t.mappings)
          declare(shell->inputs, m.to, sourceTypeOf(m, spec, source));
      }
      if (StateSpec* shell = shellAt(indexOf(state, t.from))) {
        const StateSpec* target = spec.substates[indexOf(state, t.to)].state;
        auto targetType = [&](const ParamTable* table, const std::string& name) {
          std::uint32_t k = table != nullptr ? table->find(name) : kNone;
          return k == kNone ? model::Type{} : table->params[k].type;
        };
        auto outputsRead = [&](const model::ParameterMappingList& list, const ParamTable* into) {
          for (const auto& m : list) {
            if (m.sourceType() == model::SourceType::Output)
              declare(shell->outputs, m.from, targetType(into, m.to));
          }
        };
        outputsRead(t.mappings, target != nullptr && target != shell ? &target->inputs : nullptr);
        outputsRead(t.toParentsLocal, &spec.locals);
        outputsRead(t.toParentsOutput, &spec.outputs);
      }
    }
  }

  static void markPlainLeaf(StateSpec& spec) {
    spec.plainLeaf = !spec.dynamic && spec.factory == nullptr && !spec.hasRun &&
                     spec.substates.empty() && !spec.timeout && spec.conditions.empty();
    spec.hasLocalsOrOutputs = !spec.locals.params.empty() || !spec.outputs.params.empty();
    auto hasDefault = [](const ParamSpec& p) { return p.defaultValue.has_value(); };
    spec.hasLocalOrOutputDefaults =
        std::any_of(spec.locals.params.begin(), spec.locals.params.end(), hasDefault) ||
        std::any_of(spec.outputs.params.begin(), spec.outputs.params.end(), hasDefault);
  }

  static void markTransitionsBetweenPlainLeaves(StateSpec& spec) {
    auto plain = [&spec](std::uint32_t index) {
      const SubstateSpec& sub = spec.substates[index];
      return sub.kind == SubstateKind::Local && sub.state != nullptr && sub.state->plainLeaf;
    };
    auto cannotFail = [](const std::vector<Copy>& copies) {
      return std::all_of(copies.begin(), copies.end(), [](const Copy& c) {
        return !c.convert && c.source != CopySource::DataField;
      });
    };
    for (TransitionSpec& t : spec.transitions) {
      t.betweenPlainLeaves = plain(t.from) && plain(t.to) && t.targetInputsProven &&
                             cannotFail(t.intoTarget) && cannotFail(t.toLocal) &&
                             cannotFail(t.toOutput);
    }
  }

  // True when `copies` give every input of the target substate a value of its own type, for
  // sure: each comes from an input of the parent that the parent's entry checked (required, or
  // with a default, and of the same type; inputs are read-only while the parent is active) or
  // from a constant parsed for that input's type. Entering the target then skips checkInputs().
  static bool inputsProven(const StateSpec& parent, const SubstateSpec& target,
                           const std::vector<Copy>& copies) {
    if (target.kind != SubstateKind::Local || target.state == nullptr || target.state->dynamic ||
        parent.dynamic)
      return false;
    const ParamTable& inputs = target.state->inputs;
    enum Slot : std::uint8_t { Unset, Proven, Unknown };
    std::vector<Slot> slots(inputs.size(), Unset);
    for (const Copy& c : copies) {
      const model::Type& type = inputs.params[c.to].type;
      bool proven = !c.convert;  // a conversion can fail
      if (c.source == CopySource::ParentInput) {
        const ParamSpec& from = parent.inputs.params[c.from];
        proven = proven && from.type == type && (!from.optional || from.defaultValue);
      } else {
        // A local, an output, an event parameter or a datafield may be unset or of another kind.
        proven = proven && c.source == CopySource::Constant && !type.isContainer();
      }
      // A later copy into the same input may overwrite a proven one.
      slots[c.to] = proven && slots[c.to] != Unknown ? Proven : Unknown;
    }
    return std::all_of(slots.begin(), slots.end(), [](Slot s) { return s == Proven; });
  }

  std::vector<Copy> compileCopies(const model::ParameterMappingList& mappings,
                                  const StateSpec& parent, const StateSpec* source,
                                  const ParamTable* target) {
    std::vector<Copy> out;
    if (target == nullptr)
      return out;  // into an end state or a dynamic state: nothing typed to copy
    for (const model::ParameterMapping& m : mappings) {
      Copy c;
      c.to = target->find(m.to);
      if (c.to == kNone)
        throw BuildError{"state '" + parent.name + "': mapping target '" + m.to + "' is unknown"};
      if (m.convert) c.convert = model::findConversion(*m.convert);
      switch (m.sourceType()) {
        case model::SourceType::Parent:
          c.source = CopySource::ParentInput;
          c.from = parent.inputs.find(m.from);
          if (c.from == kNone) {
            c.source = CopySource::ParentLocal;
            c.from = parent.locals.find(m.from);
          }
          break;
        case model::SourceType::Output:
          c.source = CopySource::SourceOutput;
          c.from = source != nullptr ? source->outputs.find(m.from) : kNone;
          break;
        case model::SourceType::Event:
          c.source = CopySource::EventParam;
          c.from = program_->internName(m.from);
          break;
        case model::SourceType::Value: {
          c.source = CopySource::Constant;
          auto v = json::parseAnyValue(m.value.value_or(""), target->params[c.to].type);
          if (!v)
            throw BuildError{"state '" + parent.name + "': value for '" + m.to +
                             "': " + v.error().message};
          c.from = program_->addConstant(std::move(*v));
          break;
        }
        case model::SourceType::DataField:
          c.source = CopySource::DataField;
          c.from = program_->internName(m.from);
          break;
        case model::SourceType::Unknown:
          throw BuildError{"state '" + parent.name + "': unknown sourceType '" + m.sourceTypeText +
                           "'"};
      }
      if (c.from == kNone)
        throw BuildError{"state '" + parent.name + "': mapping source '" + m.from + "' is unknown"};
      out.push_back(c);
    }
    return out;
  }

  const resolve::Workspace& ws_;
  const BuildOptions& options_;
  std::shared_ptr<Program> program_;
  std::vector<std::string> lineage_;
  std::map<std::pair<const model::Group*, std::string>, StateSpec*> specs_;
  std::set<const StateSpec*> inProgress_;
  std::map<const model::Group*, GroupRuntime*> groups_;
  std::map<const StateSpec*, StateSpec*> shells_;  // the dynamic shells, writable until built
};

}  // namespace

std::unordered_map<std::string, std::string> mergedProperties(
    const model::Group& group, const std::vector<std::string>& lineage) {
  std::unordered_map<std::string, std::string> out;
  for (const std::string& profile : lineage) {
    for (const model::Configuration& c : group.configurations) {
      if (c.profileName != profile) continue;
      std::istringstream lines(c.text);
      std::string line;
      while (std::getline(lines, line)) {
        std::string_view l = trim(line);
        if (l.empty() || l.front() == '#') continue;
        std::size_t eq = l.find('=');
        if (eq == std::string_view::npos) continue;
        out[std::string(trim(l.substr(0, eq)))] = std::string(trim(l.substr(eq + 1)));
      }
    }
  }
  return out;
}

Expected<std::shared_ptr<Program>> buildProgram(const resolve::Workspace& ws,
                                                const model::Group& group,
                                                std::string_view topState,
                                                const BuildOptions& options) {
  try {
    return Builder(ws, options).build(group, topState);
  } catch (const BuildError& e) {
    return Error{e.message};
  }
}

}  // namespace scc::launch

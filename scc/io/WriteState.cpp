// Serialises model::State, model::Group and the profile tree in the editor's style.
#include <algorithm>
#include <functional>

#include "scc/io/XmlWriter.h"
#include "scc/io/internal/XmlOut.h"

namespace scc::io {
namespace {

using detail::XmlOut;

// The editor writes parameters and substates sorted by name (byte order: upper case first), so
// a model built in code or edited by hand comes out as the editor would write it.
template <typename T>
std::vector<const T*> sortedByName(const std::vector<T>& items) {
  std::vector<const T*> out;
  out.reserve(items.size());
  for (const T& item : items)
    out.push_back(&item);
  std::stable_sort(out.begin(), out.end(),
                   [](const T* a, const T* b) { return a->name < b->name; });
  return out;
}

void writeParameters(XmlOut& x, std::string_view tag, const std::vector<model::Parameter>& params) {
  if (params.empty()) {
    x.emptyList(tag);
    return;
  }
  x.openList(tag);
  for (const model::Parameter* param : sortedByName(params)) {
    const model::Parameter& p = *param;
    x.open("Parameter").attr("name", p.name).attr("type", p.type);
    if (p.docType) x.attr("docType", *p.docType);
    x.attr("optional", p.optionalText);
    if (!p.description && p.defaults.empty()) {
      x.closeEmpty();
      continue;
    }
    x.endOpen();
    if (p.description) x.textElement("Description", *p.description);
    for (const model::DefaultValue& d : p.defaults) {
      x.open("DefaultValue");
      if (d.profile) x.attr("profile", *d.profile);
      x.attr("value", d.value, '\'');
      if (d.docValue) x.attr("docValue", *d.docValue);
      x.closeEmpty();
    }
    x.close("Parameter");
  }
  x.close(tag);
}

void writeMappings(XmlOut& x, std::string_view tag, const model::ParameterMappingList& mappings) {
  if (mappings.empty()) {
    x.emptyList(tag);
    return;
  }
  x.openList(tag);
  for (const model::ParameterMapping& m : mappings) {
    x.open("ParameterMapping")
        .attr("sourceType", m.sourceTypeText)
        .attr("from", m.from)
        .attr("to", m.to);
    if (m.convert) x.attr("convert", *m.convert);
    if (m.value) x.attr("value", *m.value, '\'');
    x.closeEmpty();
  }
  x.close(tag);
}

void writeSupportPoints(XmlOut& x, const model::SupportPoints& points) {
  if (!points.present) return;
  if (points.points.empty()) {
    x.emptyList("SupportPoints");
    return;
  }
  x.openList("SupportPoints");
  for (const model::SupportPoint& p : points.points) {
    x.open("SupportPoint").attr("posX", p.posX).attr("posY", p.posY).closeEmpty();
  }
  x.close("SupportPoints");
}

void writeSubstates(XmlOut& x, const std::vector<model::Substate>& substates) {
  if (substates.empty()) {
    x.emptyList("Substates");
    return;
  }
  x.openList("Substates");
  for (const model::Substate* substate : sortedByName(substates)) {
    const model::Substate& s = *substate;
    x.open(model::substateElementName(s.kind)).attr("name", s.name);
    switch (s.kind) {
      case model::SubstateKind::Local:
        x.attr("refuuid", s.refuuid);
        break;
      case model::SubstateKind::Remote:
        x.attr("refuuid", s.refuuid).attr("proxyName", s.proxyName);
        break;
      case model::SubstateKind::End:
        x.attr("event", s.event);
        break;
      case model::SubstateKind::DynamicRemote:
        break;
    }
    if (!s.layout.left.empty()) x.attr("left", s.layout.left);
    if (!s.layout.top.empty()) x.attr("top", s.layout.top);
    if (!s.layout.boundingSquareSize.empty())
      x.attr("boundingSquareSize", s.layout.boundingSquareSize);
    x.closeEmpty();
  }
  x.close("Substates");
}

void writeEvents(XmlOut& x, const std::vector<model::Event>& events) {
  if (events.empty()) {
    x.emptyList("Events");
    return;
  }
  x.openList("Events");
  for (const model::Event& e : events) {
    x.open("Event").attr("name", e.name);
    if (!e.description) {
      x.closeEmpty();
      continue;
    }
    x.endOpen().textElement("Description", *e.description).close("Event");
  }
  x.close("Events");
}

void writeTransitions(XmlOut& x, const std::vector<model::Transition>& transitions) {
  if (transitions.empty()) {
    x.emptyList("Transitions");
    return;
  }
  x.openList("Transitions");
  for (const model::Transition& t : transitions) {
    x.open("Transition").attr("from", t.from);
    if (!t.to.empty()) x.attr("to", t.to);
    x.attr("eventName", t.eventName).endOpen();
    writeMappings(x, "ParameterMappings", t.mappings);
    writeMappings(x, "ParameterMappingsToParentsLocal", t.toParentsLocal);
    writeMappings(x, "ParameterMappingsToParentsOutput", t.toParentsOutput);
    writeSupportPoints(x, t.supportPoints);
    x.close("Transition");
  }
  x.close("Transitions");
}

}  // namespace

std::string writeState(const model::State& s) {
  XmlOut x;
  x.open("State").attr("version", s.version).attr("name", s.name).attr("uuid", s.uuid);
  if (!s.width.empty()) x.attr("width", s.width);
  if (!s.height.empty()) x.attr("height", s.height);
  if (!s.type.empty()) x.attr("type", s.type);
  x.endOpen();
  writeParameters(x, "InputParameters", s.inputs);
  writeParameters(x, "OutputParameters", s.outputs);
  writeParameters(x, "LocalParameters", s.locals);
  writeSubstates(x, s.substates);
  writeEvents(x, s.events);
  if (s.startState) {
    x.open("StartState").attr("substateName", s.startState->substateName).endOpen();
    writeMappings(x, "ParameterMappings", s.startState->mappings);
    writeSupportPoints(x, s.startState->supportPoints);
    x.close("StartState");
  }
  writeTransitions(x, s.transitions);
  if (s.conditionsPresent || !s.conditions.empty()) {
    if (s.conditions.empty()) {
      x.emptyList("Conditions");
    } else {
      x.openList("Conditions");
      for (const model::Condition& c : s.conditions) {
        x.open("Condition").attr("event", c.event).attr("expression", c.expression).closeEmpty();
      }
      x.close("Conditions");
    }
  }
  if (s.timeout)
    x.open("Timeout").attr("event", s.timeout->event).attr("ms", s.timeout->ms).closeEmpty();
  x.close("State");
  return x.finish();
}

std::string writeGroup(const model::Group& g) {
  XmlOut x;
  x.open("StatechartGroup").attr("name", g.name).attr("package", g.package);
  if (g.generateContext) x.attr("generateContext", *g.generateContext);
  x.endOpen();
  if (g.proxies.empty()) {
    x.emptyList("Proxies");
  } else {
    x.openList("Proxies");
    for (const model::Proxy& p : g.proxies)
      x.open("Proxy").attr("value", p.value).closeEmpty();
    x.close("Proxies");
  }
  if (g.configurationsPresent || !g.configurations.empty()) {
    if (g.configurations.empty()) {
      x.emptyList("Configurations");
    } else {
      x.openList("Configurations");
      for (const model::Configuration& c : g.configurations) {
        x.open("Configuration")
            .attr("profileName", c.profileName)
            .textContent("Configuration", c.text);
      }
      x.close("Configurations");
    }
  }
  for (const model::StateEntry& e : g.states) {
    x.open("State").attr("filename", e.filename);
    if (e.visibilityText) x.attr("visibility", *e.visibilityText);
    x.closeEmpty();
  }
  x.close("StatechartGroup");
  return x.finish();
}

std::string writeProfiles(const model::ProfileTree& tree) {
  XmlOut x;
  x.openList("Profiles");
  std::function<void(const model::Profile&)> write = [&](const model::Profile& p) {
    x.open("Profile").attr("name", p.name);
    if (p.children.empty() && p.packages.empty()) {
      x.closeEmpty();
      return;
    }
    x.endOpen();
    for (const std::string& pkg : p.packages)
      x.open("Package").attr("name", pkg).closeEmpty();
    for (const model::Profile* c : p.children)
      write(*c);
    x.close("Profile");
  };
  for (const model::Profile* c : tree.root().children)
    write(*c);
  x.close("Profiles");
  return x.finish();
}

}  // namespace scc::io

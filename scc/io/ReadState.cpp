// Builds a model::State from a parsed, schema-valid <State> document.
#include <libxml/tree.h>

#include "scc/io/XmlReader.h"
#include "scc/io/internal/Read.h"
#include "scc/io/internal/Schemas.h"
#include "scc/io/internal/Xml.h"

namespace scc::io {
namespace {

using namespace detail;

class StateBuilder {
 public:
  StateBuilder(FileId file, const SourceManager& sources) : cursor_(file, sources) {}

  std::shared_ptr<model::State> build(const xmlNode* root) {
    auto state = std::make_shared<model::State>();
    state->loc = cursor_.locate(root);
    state->version = attributeOr(root, "version");
    state->name = attributeOr(root, "name");
    state->uuid = attributeOr(root, "uuid");
    state->width = attributeOr(root, "width");
    state->height = attributeOr(root, "height");
    state->type = attributeOr(root, "type");
    for (const xmlNode* c = firstElement(root); c != nullptr; c = nextElement(c)) {
      std::string_view tag = name(c);
      cursor_.locate(c);
      if (tag == "InputParameters") {
        readParameters(c, state->inputs);
      } else if (tag == "OutputParameters") {
        readParameters(c, state->outputs);
      } else if (tag == "LocalParameters") {
        readParameters(c, state->locals);
      } else if (tag == "Substates") {
        readSubstates(c, *state);
      } else if (tag == "Events") {
        readEvents(c, *state);
      } else if (tag == "StartState") {
        readStartState(c, *state);
      } else if (tag == "Transitions") {
        readTransitions(c, *state);
      } else if (tag == "Conditions") {
        state->conditionsPresent = true;
        for (const xmlNode* e = firstElement(c); e != nullptr; e = nextElement(e)) {
          state->conditions.push_back(
              {attributeOr(e, "event"), attributeOr(e, "expression"), cursor_.locate(e)});
        }
      } else if (tag == "Timeout") {
        state->timeout =
            model::Timeout{attributeOr(c, "event"), attributeOr(c, "ms"), cursor_.loc()};
      }
    }
    return state;
  }

 private:
  // A cursor that remembers the last location it computed.
  struct Cursor {
    Cursor(FileId file, const SourceManager& sources) : impl(file, sources) {}
    SourceLoc locate(const xmlNode* n) { return last = impl.locate(n); }
    [[nodiscard]] SourceLoc loc() const { return last; }
    LocationCursor impl;
    SourceLoc last;
  };

  void readParameters(const xmlNode* list, std::vector<model::Parameter>& out) {
    out.reserve(out.size() + elementCount(list));
    for (const xmlNode* p = firstElement(list); p != nullptr; p = nextElement(p)) {
      model::Parameter param;
      param.loc = cursor_.locate(p);
      param.name = attributeOr(p, "name");
      param.type = attributeOr(p, "type");
      param.docType = attribute(p, "docType");
      param.optionalText = attributeOr(p, "optional", "no");
      param.defaults.reserve(elementCount(p));
      for (const xmlNode* d = firstElement(p); d != nullptr; d = nextElement(d)) {
        if (isElement(d, "Description")) {
          cursor_.locate(d);
          param.description = textContent(d);
          continue;
        }
        model::DefaultValue dv;
        dv.loc = cursor_.locate(d);
        dv.profile = attribute(d, "profile");
        dv.value = attributeOr(d, "value");
        dv.docValue = attribute(d, "docValue");
        param.defaults.push_back(std::move(dv));
      }
      out.push_back(std::move(param));
    }
  }

  void readSubstates(const xmlNode* list, model::State& state) {
    state.substates.reserve(state.substates.size() + elementCount(list));
    for (const xmlNode* s = firstElement(list); s != nullptr; s = nextElement(s)) {
      model::Substate sub;
      sub.loc = cursor_.locate(s);
      std::string_view tag = name(s);
      if (tag == "RemoteState") {
        sub.kind = model::SubstateKind::Remote;
      } else if (tag == "DynamicRemoteState") {
        sub.kind = model::SubstateKind::DynamicRemote;
      } else if (tag == "EndState") {
        sub.kind = model::SubstateKind::End;
      }
      sub.name = attributeOr(s, "name");
      sub.refuuid = attributeOr(s, "refuuid");
      sub.proxyName = attributeOr(s, "proxyName");
      sub.event = attributeOr(s, "event");
      sub.layout.left = attributeOr(s, "left");
      sub.layout.top = attributeOr(s, "top");
      sub.layout.boundingSquareSize = attributeOr(s, "boundingSquareSize");
      state.substates.push_back(std::move(sub));
    }
  }

  void readEvents(const xmlNode* list, model::State& state) {
    state.events.reserve(state.events.size() + elementCount(list));
    for (const xmlNode* e = firstElement(list); e != nullptr; e = nextElement(e)) {
      model::Event ev;
      ev.loc = cursor_.locate(e);
      ev.name = attributeOr(e, "name");
      if (const xmlNode* d = firstElement(e)) {
        cursor_.locate(d);
        ev.description = textContent(d);
      }
      state.events.push_back(std::move(ev));
    }
  }

  void readMappings(const xmlNode* list, model::ParameterMappingList& out) {
    out.reserve(out.size() + elementCount(list));
    for (const xmlNode* m = firstElement(list); m != nullptr; m = nextElement(m)) {
      model::ParameterMapping pm;
      pm.loc = cursor_.locate(m);
      pm.sourceTypeText = attributeOr(m, "sourceType");
      pm.from = attributeOr(m, "from");
      pm.to = attributeOr(m, "to");
      pm.convert = attribute(m, "convert");
      pm.value = attribute(m, "value");
      out.push_back(std::move(pm));
    }
  }

  void readSupportPoints(const xmlNode* list, model::SupportPoints& out) {
    out.present = true;
    out.points.reserve(out.points.size() + elementCount(list));
    for (const xmlNode* p = firstElement(list); p != nullptr; p = nextElement(p)) {
      out.points.push_back({attributeOr(p, "posX"), attributeOr(p, "posY"), cursor_.locate(p)});
    }
  }

  void readStartState(const xmlNode* node, model::State& state) {
    model::StartState start;
    start.loc = cursor_.loc();
    start.substateName = attributeOr(node, "substateName");
    for (const xmlNode* c = firstElement(node); c != nullptr; c = nextElement(c)) {
      cursor_.locate(c);
      if (isElement(c, "ParameterMappings")) readMappings(c, start.mappings);
      if (isElement(c, "SupportPoints")) readSupportPoints(c, start.supportPoints);
    }
    state.startState = std::move(start);
  }

  void readTransitions(const xmlNode* list, model::State& state) {
    state.transitions.reserve(state.transitions.size() + elementCount(list));
    for (const xmlNode* t = firstElement(list); t != nullptr; t = nextElement(t)) {
      model::Transition tr;
      tr.loc = cursor_.locate(t);
      tr.from = attributeOr(t, "from");
      tr.to = attributeOr(t, "to");
      tr.eventName = attributeOr(t, "eventName");
      for (const xmlNode* c = firstElement(t); c != nullptr; c = nextElement(c)) {
        SourceLoc at = cursor_.locate(c);
        std::string_view tag = name(c);
        if (tag == "ParameterMappings") {
          tr.mappingsLoc = at;
          readMappings(c, tr.mappings);
        } else if (tag == "ParameterMappingsToParentsLocal") {
          tr.toParentsLocalLoc = at;
          readMappings(c, tr.toParentsLocal);
        } else if (tag == "ParameterMappingsToParentsOutput") {
          tr.toParentsOutputLoc = at;
          readMappings(c, tr.toParentsOutput);
        } else if (tag == "SupportPoints") {
          readSupportPoints(c, tr.supportPoints);
        }
      }
      state.transitions.push_back(std::move(tr));
    }
  }

  Cursor cursor_;
};

}  // namespace

std::shared_ptr<model::State> readState(FileId file, const SourceManager& sources,
                                        DiagnosticEngine& diags) {
  DocPtr doc = parseXml(file, sources, diags);
  if (!doc) return nullptr;
  const xmlNode* root = xmlDocGetRootElement(doc.get());
  if (!detail::expectRoot(root, "State", file, sources, diags)) return nullptr;
  if (!validateSchema(doc.get(), SchemaKind::State, file, sources, diags)) return nullptr;
  return StateBuilder(file, sources).build(root);
}

}  // namespace scc::io

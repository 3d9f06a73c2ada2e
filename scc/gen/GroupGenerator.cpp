#include "scc/gen/GroupGenerator.h"

#include <set>

#include "scc/gen/CppNames.h"
#include "scc/model/ProxyCatalog.h"
#include "scc/model/StateSignature.h"
#include "scc/resolve/Resolver.h"
#include "scc/support/Text.h"

namespace scc::gen {
namespace fs = std::filesystem;
using kainjow::mustache::data;

namespace {

// Names the generated code reserves inside a state's class.
const std::set<std::string> kReserved = {"EventTag", "Inputs", "Locals",  "Outputs",   "in",
                                         "local",    "out",    "GetName", "kSignature"};

class NameChecker {
 public:
  NameChecker(const SourceManager& sources, DiagnosticEngine& diags)
      : sources_(sources), diags_(diags) {}

  void check(std::string_view what, const std::string& name, SourceLoc element,
             std::string_view attribute) {
    if (isCppIdentifier(name)) return;
    ok_ = false;
    diags_
        .report(Rule::GenerateBadName, sources_.attributeLoc(element, attribute),
                std::string(what) + " '" + name +
                    "' is not a C++ identifier, so scc generate cannot name it in code")
        .note(
            "rename it to letters, digits and '_' (not starting with a digit), and not a C++ "
            "keyword");
  }
  void reserved(std::string_view what, const std::string& name, SourceLoc element,
                std::string_view attribute) {
    if (!kReserved.contains(name)) return;
    ok_ = false;
    diags_.report(Rule::GenerateBadName, sources_.attributeLoc(element, attribute),
                  std::string(what) + " '" + name +
                      "' clashes with a name of the generated class; rename it");
  }
  [[nodiscard]] bool ok() const { return ok_; }

 private:
  const SourceManager& sources_;
  DiagnosticEngine& diags_;
  bool ok_ = true;
};

std::string oneLine(std::string s) {
  for (char& c : s) {
    if (c == '\n' || c == '\r') c = ' ';
  }
  return std::string(trim(s));
}

data parameterList(const std::vector<model::Parameter>& params) {
  data list = data::type::list;
  for (std::size_t slot = 0; slot < params.size(); ++slot) {
    const model::Parameter& p = params[slot];
    const model::Type type = p.parsedType();
    data item;
    item.set("name", p.name);
    item.set("type", cppType(type));
    item.set("slot", std::to_string(slot));
    std::string doc = type.docName() + (p.isOptional() ? ", optional" : "");
    if (p.description) doc += ": " + oneLine(*p.description);
    item.set("doc", doc);
    list.push_back(item);
  }
  return list;
}

data proxyData(const model::Group& group, data& headers) {
  data list = data::type::list;
  std::set<std::string> seenHeaders;
  headers = data::type::list;
  for (const model::Proxy& p : group.proxies) {
    const model::ProxyInfo* info = model::findProxy(p.value);
    if (info == nullptr) continue;  // validate warns; there is no typed getter for it
    data item;
    item.set("key", p.value);
    item.set("getter", std::string(info->getter));
    item.set("type", "::scc::components::" + std::string(info->component));
    item.set("summary", std::string(info->summary));
    list.push_back(item);
    if (seenHeaders.insert(std::string(info->header)).second) {
      data h;
      h.set("path", std::string(info->header));
      headers.push_back(h);
    }
  }
  return list;
}

std::size_t countKnownProxies(const model::Group& group) {
  std::size_t n = 0;
  for (const model::Proxy& p : group.proxies)
    n += model::findProxy(p.value) != nullptr ? 1 : 0;
  return n;
}

}  // namespace

std::optional<std::vector<GeneratedFile>> generateGroup(const resolve::Workspace& ws,
                                                        const model::Group& group,
                                                        const fs::path& userCodeDir,
                                                        const TemplateSet& templates,
                                                        DiagnosticEngine& diags) {
  const SourceManager& sources = ws.sources();
  NameChecker names(sources, diags);
  names.check("group name", group.name, group.loc, "name");
  for (const model::StateEntry& e : group.states) {
    if (!e.state) continue;
    const model::State& s = *e.state;
    names.check("state name", s.name, s.loc, "name");
    names.reserved("state name", s.name, s.loc, "name");
    for (const auto* list : {&s.inputs, &s.outputs, &s.locals}) {
      for (const model::Parameter& p : *list) {
        names.check("parameter name", p.name, p.loc, "name");
        if (!p.parsedType().valid()) {
          diags.report(Rule::TypeUnknown, sources.attributeLoc(p.loc, "type"),
                       "parameter '" + p.name + "' has unknown type '" + p.type +
                           "'; scc generate needs its C++ type");
          return std::nullopt;
        }
      }
    }
    for (const std::string& ev : s.raisableEvents()) {
      const model::Event* declared = s.findEvent(ev);
      SourceLoc at = declared != nullptr ? declared->loc : s.loc;
      names.check("event name", ev, at, declared != nullptr ? "name" : "uuid");
      names.reserved("event name", ev, at, "name");
      if (ev == s.name) {
        diags.report(
            Rule::GenerateBadName, sources.attributeLoc(at, "name"),
            "event '" + ev +
                "' has the name of its state; the generated event type would be hidden by the "
                "state's class; rename one of them");
        return std::nullopt;
      }
    }
  }
  if (!names.ok()) return std::nullopt;

  std::vector<GeneratedFile> out;
  fs::path dir = group.name;
  out.push_back({dir / ".clang-format", templates.render("clang-format", data())});
  data headers;
  data proxies = proxyData(group, headers);

  data context;
  context.set("group", group.name);
  context.set("groupFile", group.file.filename().string());
  context.set("proxies", proxies);
  context.set("headers", headers);
  context.set("proxyCount", std::to_string(countKnownProxies(group)));
  std::vector<std::string> keys;
  for (const model::Proxy& p : group.proxies) {
    if (model::findProxy(p.value) != nullptr) keys.push_back("\"" + p.value + "\"");
  }
  context.set("requiredInit", "{" + join(keys, ", ") + "}");
  out.push_back({dir / (group.name + "StatechartContext.generated.h"),
                 templates.render("context.generated.h", context)});

  data classes = data::type::list;
  for (const model::StateEntry& e : group.states) {
    if (!e.state) continue;
    const model::State& s = *e.state;
    data d;
    d.set("group", group.name);
    d.set("state", s.name);
    d.set("xmlFile", e.filename);
    d.set("signature", model::stateSignature(s));
    d.set("inputs", parameterList(s.inputs));
    d.set("locals", parameterList(s.locals));
    d.set("outputs", parameterList(s.outputs));
    data events = data::type::list;
    std::vector<std::string> raisable = s.raisableEvents();
    for (std::size_t k = 0; k < raisable.size(); ++k) {
      data item;
      item.set("name", raisable[k]);
      item.set("index", std::to_string(k));  // its place in the signature's "ev:" list
      events.push_back(item);
    }
    d.set("events", events);
    out.push_back({dir / (s.name + ".generated.h"), templates.render("state.generated.h", d)});
    std::error_code ec;
    if (fs::exists(userCodeDir / (s.name + ".h"), ec)) {
      data cls;
      cls.set("group", group.name);
      cls.set("state", s.name);
      classes.push_back(cls);
    }
  }
  data plugin;
  plugin.set("group", group.name);
  plugin.set("classes", classes);
  out.push_back({dir / (group.name + "Plugin.generated.cpp"),
                 templates.render("plugin.generated.cpp", plugin)});
  return out;
}

std::vector<GeneratedFile> skeletonFiles(const model::Group& group, const TemplateSet& templates) {
  std::vector<GeneratedFile> out;
  for (const model::StateEntry& e : group.states) {
    if (!e.state) continue;
    const model::State& s = *e.state;
    data d;
    d.set("group", group.name);
    d.set("state", s.name);
    std::vector<std::string> events = s.raisableEvents();
    data first = data::type::list;
    if (!events.empty()) {
      data item;
      item.set("name", events.front());
      first.push_back(item);
    }
    d.set("firstEvent", first);
    out.push_back({s.name + ".h", templates.render("skeleton.h", d)});
    out.push_back({s.name + ".cpp", templates.render("skeleton.cpp", d)});
  }
  return out;
}

std::vector<fs::path> generationInputs(const resolve::Workspace& ws, const model::Group& group) {
  std::vector<fs::path> out;
  for (const model::Group* g : resolve::dependencyClosure(ws, {&group})) {
    out.push_back(g->file);
    for (const model::StateEntry& e : g->states)
      out.push_back(g->dir / e.filename);
  }
  return out;
}

}  // namespace scc::gen

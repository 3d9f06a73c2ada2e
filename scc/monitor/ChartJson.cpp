#include "scc/monitor/ChartJson.h"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <set>

#include "scc/resolve/Resolver.h"

namespace scc::monitor {
namespace {

using nlohmann::json;

constexpr int kMaxDepth = 12;

// The editor writes numbers as text ("123.5"); none or a bad one is null (the page lays out).
json number(const std::string& text) {
  if (text.empty()) return nullptr;
  char* end = nullptr;
  double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str()) return nullptr;
  return v;
}

json names(const std::vector<model::Parameter>& params) {
  json out = json::array();
  for (const model::Parameter& p : params)
    out.push_back(p.name);
  return out;
}

json points(const model::SupportPoints& sp) {
  json out = json::array();
  for (const model::SupportPoint& p : sp.points) {
    json x = number(p.posX), y = number(p.posY);
    if (!x.is_null() && !y.is_null()) out.push_back(json::array({x, y}));
  }
  return out;
}

const char* kindName(model::SubstateKind kind) {
  switch (kind) {
    case model::SubstateKind::Local:
      return "local";
    case model::SubstateKind::Remote:
      return "remote";
    case model::SubstateKind::DynamicRemote:
      return "dynamic";
    case model::SubstateKind::End:
      return "end";
  }
  return "local";
}

class Builder {
 public:
  explicit Builder(const resolve::Workspace& ws) : ws_(ws) {}

  // `label`: the substate's name in its parent (the run's state itself: its own name).
  json node(const model::Group& group, const model::State& state, const std::string& path,
            const std::string& label, int depth) {
    json n{{"path", path},
           {"name", label},
           {"stateName", state.name},
           {"group", group.name},
           {"width", number(state.width)},
           {"height", number(state.height)},
           {"inputs", names(state.inputs)},
           {"outputs", names(state.outputs)},
           {"locals", names(state.locals)},
           {"substates", json::array()},
           {"transitions", json::array()}};
    if (state.startState) {
      n["start"] = state.startState->substateName;
      n["startPoints"] = points(state.startState->supportPoints);
    }
    onPath_.insert(&state);
    for (const model::Substate& sub : state.substates) {
      json s{{"name", sub.name},
             {"kind", kindName(sub.kind)},
             {"left", number(sub.layout.left)},
             {"top", number(sub.layout.top)},
             {"size", number(sub.layout.boundingSquareSize)},
             {"state", nullptr}};
      if (sub.isEnd()) s["event"] = sub.event;
      resolve::ResolvedSubstate r = resolve::resolveSubstate(ws_, group, sub);
      if (!r.groupName.empty()) s["group"] = r.groupName;
      const model::State* target = r.ok() ? r.target.state() : nullptr;
      if (target != nullptr && depth < kMaxDepth && !onPath_.contains(target))
        s["state"] = node(*r.target.group, *target, path + "/" + sub.name, sub.name, depth + 1);
      n["substates"].push_back(std::move(s));
    }
    onPath_.erase(&state);
    for (const model::Transition& t : state.transitions) {
      n["transitions"].push_back({{"from", t.from},
                                  {"to", t.to},
                                  {"event", t.eventName},
                                  {"points", points(t.supportPoints)}});
    }
    return n;
  }

 private:
  const resolve::Workspace& ws_;
  std::set<const model::State*> onPath_;
};

}  // namespace

std::string chartJson(const resolve::Workspace& ws, const model::Group& group,
                      const model::State& state, const std::string& mode) {
  Builder b(ws);
  json chart{{"mode", mode},
             {"title", group.name + "::" + state.name},
             {"root", b.node(group, state, state.name, state.name, 0)}};
  return chart.dump();
}

}  // namespace scc::monitor

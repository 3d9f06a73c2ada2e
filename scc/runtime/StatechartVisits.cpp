// Statechart: the states it does not run itself. A remote state's visit runs in its group's
// offerer (RemoteStates), a DynamicRemoteState's target is compiled on demand from the state
// library and visited the same way; both report back through remoteFinished().
#include <algorithm>

#include "scc/runtime/StateLibrary.h"
#include "scc/runtime/Statechart.h"
#include "scc/runtime/Trace.h"
#include "scc/runtime/VisitRunner.h"

namespace scc::runtime {

void Statechart::enterRemote(Instance& i, std::uint64_t g) {
  const StateSpec& spec = i.spec;
  RemoteStates::Parameters inputs;
  for (std::size_t k = 0; k < spec.inputs.size(); ++k) {
    if (i.inputs.values[k].isSet())
      inputs.emplace_back(spec.inputs.params[k].name, i.inputs.values[k]);
  }
  visitRemote(i, g, *remote_, spec.group->name, spec.name, inputs);
}

void Statechart::visitRemote(Instance& i, std::uint64_t g, RemoteStates& via,
                             const std::string& group, const std::string& state,
                             const RemoteStates::Parameters& inputs) {
  i.remote.store(true, std::memory_order_relaxed);
  i.remoteDone.store(false, std::memory_order_relaxed);
  i.remoteVia = &via;
  auto done = [this, &i, g](const std::string& event, RemoteStates::Parameters outputs,
                            const std::string& reason) {
    remoteFinished(i, g, event, std::move(outputs), reason);
  };
  TraceTap* tap = trace_ != nullptr ? trace_->tap() : nullptr;
  if (tap == nullptr) {
    i.remoteHandle = via.enter(group, state, inputs, std::move(done));
    return;
  }
  // A live view follows the visit: its paths ("Target/Sub") under this state's ("Top/Remote/Sub").
  i.remoteHandle = via.enterWatched(
      group, state, inputs, std::move(done), [tap, &i, g](std::vector<std::string> active) {
        if (!i.isVisit(g)) return;  // a late report of a visit that is over
        for (std::string& p : active) {
          std::size_t slash = p.find('/');
          p = slash == std::string::npos ? i.path : i.path + p.substr(slash);
        }
        tap->remoteActive(i.path, std::move(active));
      });
}

// A DynamicRemoteState (paper 3.3.8): its inputs name the target (proxyName, stateName); the
// target is compiled on demand, its inputs are checked against what the transition mapped, and
// it is visited like a remote state: in its offerer if its group is remote, else in-process.
void Statechart::enterDynamic(Instance& i, std::uint64_t g) {
  const std::string where = "DynamicRemoteState '" + i.path + "'";
  const std::string* proxyName = i.inputs.values[0].get<std::string>();
  const std::string* stateName = i.inputs.values[1].get<std::string>();
  if (proxyName == nullptr || stateName == nullptr) {
    fail(i, g, where + ": its inputs proxyName and stateName must be strings");
    return;
  }
  if (library_ == nullptr) {
    fail(i, g,
         where + " cannot be entered: this run has no state library to find '" + *stateName +
             "' in");
    return;
  }
  std::string group = library_->groupOfOfferer(*proxyName);
  if (group.empty()) {
    fail(i, g, where + ": proxyName '" + *proxyName + "' names no group on the package path");
    return;
  }
  auto target = library_->program(group, *stateName);
  if (!target) {
    fail(i, g,
         where + ": cannot enter '" + group + "::" + *stateName + "': " + target.error().message);
    return;
  }
  std::string mismatch = dynamicMismatch(i, *(*target)->top(), group + "::" + *stateName);
  if (!mismatch.empty()) {
    fail(i, g, where + ": " + mismatch);
    return;
  }
  RemoteStates::Parameters inputs;
  for (std::size_t k = 2; k < i.spec.inputs.size(); ++k) {
    if (i.inputs.values[k].isSet())
      inputs.emplace_back(i.spec.inputs.params[k].name, i.inputs.values[k]);
  }
  if (trace_ != nullptr) trace_->note("dynamic.resolved", i.path, group + "::" + *stateName);
  bool remote = remote_ != nullptr && remote_->isRemote(group);
  visitRemote(i, g, remote ? *remote_ : localVisits(), group, *stateName, inputs);
}

std::string Statechart::dynamicMismatch(const Instance& i, const StateSpec& target,
                                        const std::string& name) const {
  std::vector<std::string> mapped;
  for (std::size_t k = 2; k < i.spec.inputs.size(); ++k) {
    const Value& v = i.inputs.values[k];
    const std::string& input = i.spec.inputs.params[k].name;
    if (!v.isSet()) continue;
    mapped.push_back(input);
    std::uint32_t slot = target.inputs.find(input);
    if (slot == kNone) return "the target '" + name + "' has no input '" + input + "'";
    const ParamSpec& p = target.inputs.params[slot];
    if (v.kind() != p.type.kind || (p.type.isContainer() && v.type() != p.type)) {
      return "input '" + input + "' of the target '" + name + "' must be " + p.type.docName() +
             ", got " + v.type().docName();
    }
  }
  for (const ParamSpec& p : target.inputs.params) {
    if (p.optional || p.defaultValue ||
        std::find(mapped.begin(), mapped.end(), p.name) != mapped.end())
      continue;
    return "the target '" + name + "' requires input '" + p.name + "' (" + p.type.docName() +
           "), which is not mapped";
  }
  return {};
}

RemoteStates& Statechart::localVisits() {
  std::lock_guard lock(localVisitsMutex_);
  if (!localVisits_) {
    localVisits_ = std::make_unique<VisitRunner>(*library_, components_);
    localVisits_->setRemoteStates(remote_);
  }
  return *localVisits_;
}

void Statechart::remoteFinished(Instance& i, std::uint64_t g, const std::string& event,
                                RemoteStates::Parameters outputs, const std::string& reason) {
  Event e;
  e.source = &i;
  e.generation = g;
  e.setReason(reason);
  {
    std::lock_guard lock(i.paramMutex);
    if (!i.isVisit(g)) return;  // left meanwhile: nothing to report
    i.remoteDone.store(true, std::memory_order_relaxed);
    const ParamTable& table = i.spec.outputs;
    for (auto& [name, value] : outputs) {
      std::uint32_t slot = table.find(name);
      // A dynamic state's outputs take whatever type its target gave them.
      if (slot != kNone && (i.spec.dynamic || value.type() == table.params[slot].type)) {
        i.outputs.values[slot] = std::move(value);
      }
    }
  }
  auto id = program_->findEvent(event);
  e.id = id ? *id : kFailure;
  if (!id)
    e.setReason("remote state '" + i.path + "' ended with event '" + event +
                "', which this statechart does not know");
  post(std::move(e));
}

}  // namespace scc::runtime

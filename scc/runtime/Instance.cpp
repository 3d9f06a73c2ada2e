#include "scc/runtime/Instance.h"

#include "scc/runtime/UserState.h"

namespace scc::runtime {

Instance::Instance(const StateSpec& s, Instance* p, std::uint32_t index, std::string statePath)
    : spec(s), parent(p), indexInParent(index), path(std::move(statePath)) {
  inputs.resize(spec.inputs.size());
  nextInputs.resize(spec.inputs.size());
  locals.resize(spec.locals.size());
  outputs.resize(spec.outputs.size());
  children_.resize(spec.substates.size());
  if (spec.hasSubstates()) level = std::make_unique<Level>();
}

Instance::~Instance() = default;

Instance& Instance::createChild(std::uint32_t index) {
  const SubstateSpec& sub = spec.substates[index];
  children_[index] = std::make_unique<Instance>(*sub.state, this, index, path + "/" + sub.name);
  return *children_[index];
}

}  // namespace scc::runtime

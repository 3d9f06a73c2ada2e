#include "scc/runtime/Program.h"

#include <algorithm>

namespace scc::runtime {

std::uint32_t ParamTable::find(std::string_view name) const {
  for (std::size_t i = 0; i < params.size(); ++i) {
    if (params[i].name == name) return static_cast<std::uint32_t>(i);
  }
  return kNone;
}

Program::Program() {
  internEvent("Failure");
}

EventId Program::internEvent(std::string_view name) {
  auto it = eventIds_.find(std::string(name));
  if (it != eventIds_.end()) return it->second;
  auto id = static_cast<EventId>(eventNames_.size());
  eventNames_.emplace_back(name);
  eventIds_.emplace(std::string(name), id);
  return id;
}

std::optional<EventId> Program::findEvent(std::string_view name) const {
  auto it = eventIds_.find(std::string(name));
  if (it == eventIds_.end()) return std::nullopt;
  return it->second;
}

std::uint32_t Program::internName(std::string_view name) {
  auto it = nameIds_.find(std::string(name));
  if (it != nameIds_.end()) return it->second;
  auto id = static_cast<std::uint32_t>(names_.size());
  names_.emplace_back(name);
  nameIds_.emplace(std::string(name), id);
  return id;
}

std::uint32_t Program::addConstant(Value v) {
  constants_.push_back(std::move(v));
  return static_cast<std::uint32_t>(constants_.size() - 1);
}

StateSpec& Program::addState() {
  return states_.emplace_back();
}
GroupRuntime& Program::addGroup() {
  return groups_.emplace_back();
}

}  // namespace scc::runtime

#pragma once
// An event for a statechart level: raised by a substate instance (its source) for the parent
// that decides the transition. It carries the source's visit (generation), so that an event
// for a state that has been left since is dropped.
#include <cstdint>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "scc/runtime/EventTypes.h"
#include "scc/runtime/Program.h"

namespace scc::runtime {

class Instance;

// What few events carry: parameters, and why for a Failure. Behind one pointer, so that the
// common event (none of either) is four words to build, move and destroy.
struct EventPayload {
  EventParameters params;
  std::string reason;
};

struct Event {
  EventId id = 0;
  std::uint32_t endState = kNone;  // a parent's finishing event: the end state it reached
  Instance* source = nullptr;
  std::uint64_t generation = 0;
  std::unique_ptr<EventPayload> payload;  // null: no parameters, no reason

  [[nodiscard]] const EventParameters& params() const {
    return payload ? payload->params : kNoParams;
  }
  [[nodiscard]] const std::string& reason() const { return payload ? payload->reason : kNoReason; }
  void setParams(EventParameters params) {
    if (!params.empty()) ensurePayload().params = std::move(params);
  }
  void setReason(std::string reason) {
    if (!reason.empty()) ensurePayload().reason = std::move(reason);
  }

 private:
  EventPayload& ensurePayload() {
    if (!payload) payload = std::make_unique<EventPayload>();
    return *payload;
  }
  static inline const EventParameters kNoParams{};
  static inline const std::string kNoReason{};
};

}  // namespace scc::runtime

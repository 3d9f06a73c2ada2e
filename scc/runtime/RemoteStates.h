#pragma once
// Where states of other groups run when they are not in this process (groups are units of
// distribution: scc-run(1), PROCESS MODEL). The executor enters a RemoteState whose group is
// remote through this interface instead of running it locally: the caller cannot tell the
// difference except in speed, and in Failure when the other process dies. scc/wire implements it
// over ZeroC Ice.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "scc/model/Value.h"

namespace scc::runtime {

class RemoteStates {
 public:
  using Parameters = std::vector<std::pair<std::string, model::Value>>;
  // Called exactly once per visit, from any thread: with the event the remote state ended with
  // and its outputs, or with "Failure" and a reason (also when its process died).
  using Done =
      std::function<void(const std::string& event, Parameters outputs, const std::string& reason)>;
  // A watched visit's active states, for a live view (scc run --monitor): paths of the visit's
  // own chart ("Target/Sub/Leaf", the visited state first), each time they change (over a wire:
  // at most every 100 ms). From any thread; it may still come once after `done`.
  using Progress = std::function<void(std::vector<std::string> active)>;

  virtual ~RemoteStates() = default;
  // True if the states of `group` run in another process.
  [[nodiscard]] virtual bool isRemote(const std::string& group) const = 0;
  // Starts a visit of group/state with these inputs; returns a handle for breakVisit.
  virtual std::uint64_t enter(const std::string& group, const std::string& state,
                              const Parameters& inputs, Done done) = 0;
  // enter(), telling `progress` what the visit has active while it runs; where that cannot be
  // followed, a plain enter().
  virtual std::uint64_t enterWatched(const std::string& group, const std::string& state,
                                     const Parameters& inputs, Done done,
                                     const Progress& /*progress*/) {
    return enter(group, state, inputs, std::move(done));
  }
  // The parent was left while the visit ran: break it there (its onBreak runs remotely). `done`
  // is not called after this.
  virtual void breakVisit(std::uint64_t handle) = 0;
};

}  // namespace scc::runtime

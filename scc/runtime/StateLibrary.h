#pragma once
// Compiles states on demand: the target of a DynamicRemoteState is only known when it is
// entered, and an offerer compiles each state it is asked to run. The runtime asks through this
// interface; the launcher implements it over the workspace (scc/launch/WorkspaceLibrary.h), so
// that the runtime needs neither the XML reader nor the workspace. Implementations are
// thread-safe: a visit may enter a dynamic state from any thread.
#include <memory>
#include <string>
#include <string_view>

#include "scc/runtime/Program.h"
#include "scc/support/Expected.h"

namespace scc::runtime {

class StateLibrary {
 public:
  virtual ~StateLibrary() = default;
  // The program whose top state is group/state. With `publicOnly`, a private state is an
  // error (only public states may be used from another group, scc-format(5)).
  virtual Expected<std::shared_ptr<const Program>> program(std::string_view group,
                                                           std::string_view state,
                                                           bool publicOnly = true) = 0;
  // The group's name for an offerer name ("XRemoteStateOfferer" -> "X"), or "" if none.
  [[nodiscard]] virtual std::string groupOfOfferer(std::string_view proxyName) const = 0;
};

}  // namespace scc::runtime

#pragma once
// scc run's distributed mode (groups are units of distribution, scc-run(1) PROCESS MODEL): the
// top state's group runs in scc run itself; every other group the top state reaches
// (transitively) runs in its own RemoteStateOfferer process, started here, found through a
// locator served here, and restarted when it dies. Destroying it breaks open visits and stops
// every offerer.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "scc/runtime/RemoteStates.h"

namespace Ice {
class Communicator;
}
namespace scc::wire {
class LocalLocator;
}
#include "scc/launch/RunOptions.h"

namespace scc::launch {

class DistributedRun {
 public:
  // Starts the offerers of `remoteGroups` and waits until each answers; null with `error` if
  // one cannot be started (those already started are stopped). With --locator/--ice-config
  // the offerers are deployed ones (scc deploy): only waits until each answers there.
  // `beforeOfferers` (started offerers only) runs once the locator is up and before the first
  // offerer starts: where scc run registers the components it serves (a simulated robot's),
  // which the offerers wait for.
  using BeforeOfferers =
      std::function<void(const std::shared_ptr<Ice::Communicator>&, wire::LocalLocator&)>;
  static std::unique_ptr<DistributedRun> start(const RunOptions& options,
                                               const std::vector<std::string>& packageRoots,
                                               const std::vector<std::string>& remoteGroups,
                                               std::string& error,
                                               const BeforeOfferers& beforeOfferers = {});
  virtual ~DistributedRun() = default;
  virtual runtime::RemoteStates& remoteStates() = 0;
  // The communicator whose locator finds the offerers, and the components (the top group's).
  [[nodiscard]] virtual std::shared_ptr<Ice::Communicator> communicator() const = 0;
  // Stops the offerers (idempotent; the destructor does it too).
  virtual void stop() = 0;
};

}  // namespace scc::launch

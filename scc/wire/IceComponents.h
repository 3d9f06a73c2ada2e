#pragma once
// Components over Ice (paper 3.3.6, 5.1): a group's offerer uses the units of a simulation or
// robot in another process. The servants and clients are in ComponentAdapters.h (which kinds
// travel: ComponentKinds.h), the serving side in ComponentServer.h. The directory finds a
// group's components as well-known Ice objects through the locator (the launcher's, or
// IceGrid's), by the names in the group's configuration.
#include <chrono>
#include <condition_variable>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include <Ice/Ice.h>

#include "scc/runtime/Program.h"
#include "scc/runtime/StatechartContext.h"
#include "scc/wire/ComponentAdapters.h"

namespace scc::wire {

// The Ice identity of each component a group uses: the configured name
// ("ArmarX.<Group>RemoteStateOfferer.KinematicUnitName = Armar3KinematicUnit"), else the
// proxy key's member ("kinematicUnit").
std::map<std::string, std::string> componentNames(const runtime::GroupRuntime& group);

// What a process that has the components serves (ComponentServer's names, identity -> proxy
// key): every kind under its catalogue member ("handUnit"), and under every name `groups`
// configure for it, so that any group of the run finds it.
std::map<std::string, std::string> servedComponentNames(
    const std::vector<runtime::GroupRuntime>& groups);

class IceComponentDirectory : public runtime::ComponentDirectory {
 public:
  // `names`: proxy key -> Ice identity (componentNames()).
  IceComponentDirectory(std::shared_ptr<Ice::Communicator> communicator,
                        std::map<std::string, std::string> names);
  ~IceComponentDirectory() override;
  IceComponentDirectory(const IceComponentDirectory&) = delete;
  IceComponentDirectory& operator=(const IceComponentDirectory&) = delete;

  [[nodiscard]] std::shared_ptr<void> find(std::string_view proxyKey,
                                           std::type_index type) const override;

  // The keys of the components that do not answer now.
  [[nodiscard]] std::vector<std::string> unreachable() const;
  // Waits until every component answers; false (with the missing ones) on timeout.
  bool waitReachable(std::chrono::milliseconds timeout, std::vector<std::string>& missing) const;
  // Checks them every `period` and calls `changed(allReachable, missing)` whenever that
  // changes: the group is told when one goes away and when it is back.
  void watch(std::chrono::milliseconds period,
             std::function<void(bool, const std::vector<std::string>&)> changed);

 private:
  std::shared_ptr<Ice::Communicator> communicator_;
  std::map<std::string, std::string> names_;
  mutable std::mutex mutex_;
  mutable std::map<std::string, std::shared_ptr<void>> clients_;
  std::mutex watchMutex_;
  std::condition_variable stop_;
  bool stopping_ = false;
  std::thread watcher_;
};

}  // namespace scc::wire

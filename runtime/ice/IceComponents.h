#pragma once
// Components over Ice (paper 3.3.6, 5.1): a group's offerer uses the units of a simulation or
// robot in another process. A servant wraps a C++ component object (runtime/components/*.h);
// a client implements the same C++ interface by calling the proxy, so user code cannot tell.
// The directory finds a group's components as well-known Ice objects through the locator
// (the launcher's, or IceGrid's), by the names in the group's configuration.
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

#include "runtime/Program.h"
#include "runtime/StatechartContext.h"
#include "runtime/components/KinematicUnit.h"
#include "runtime/ice/Components.h"

namespace scc::wire {

// Serves a C++ KinematicUnit as scc::wire::KinematicUnit.
std::shared_ptr<Ice::Object> makeKinematicUnitServant(std::shared_ptr<components::KinematicUnit> unit);
// A C++ KinematicUnit that calls the proxy (an Ice error becomes std::runtime_error, and so
// the calling state's Failure).
std::shared_ptr<components::KinematicUnit> makeKinematicUnitClient(std::shared_ptr<KinematicUnitPrx> proxy);

// The Ice identity of each component a group uses: the configured name
// ("ArmarX.<Group>RemoteStateOfferer.KinematicUnitName = Armar3KinematicUnit"), else the
// proxy key's member ("kinematicUnit").
std::map<std::string, std::string> componentNames(const runtime::GroupRuntime& group);

class IceComponentDirectory : public runtime::ComponentDirectory {
public:
  // `names`: proxy key -> Ice identity (componentNames()).
  IceComponentDirectory(std::shared_ptr<Ice::Communicator> communicator, std::map<std::string, std::string> names);
  ~IceComponentDirectory() override;
  IceComponentDirectory(const IceComponentDirectory&) = delete;
  IceComponentDirectory& operator=(const IceComponentDirectory&) = delete;

  [[nodiscard]] std::shared_ptr<void> find(std::string_view proxyKey, std::type_index type) const override;

  // The keys of the components that do not answer now.
  [[nodiscard]] std::vector<std::string> unreachable() const;
  // Waits until every component answers; false (with the missing ones) on timeout.
  bool waitReachable(std::chrono::milliseconds timeout, std::vector<std::string>& missing) const;
  // Checks them every `period` and calls `changed(allReachable, missing)` whenever that
  // changes: the group is told when one goes away and when it is back.
  void watch(std::chrono::milliseconds period, std::function<void(bool, const std::vector<std::string>&)> changed);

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

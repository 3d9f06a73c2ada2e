#pragma once
// The locator of one `scc run` (what IceGrid's registry is for a deployment): offerers and
// component servers register their adapters here when they activate (Ice does that itself
// for an adapter with an AdapterId), and callers resolve "<Group>RemoteStateOfferer@..."
// through it. A restarted offerer registers its new endpoints, so callers find it again.
#include <chrono>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <Ice/Ice.h>

namespace scc::wire {

class LocalLocator {
 public:
  // Serves on its own adapter at `endpoints` (an ephemeral port on 127.0.0.1 by default).
  explicit LocalLocator(std::shared_ptr<Ice::Communicator> communicator,
                        const std::string& endpoints = "tcp -h 127.0.0.1 -p 0");
  ~LocalLocator();
  LocalLocator(const LocalLocator&) = delete;
  LocalLocator& operator=(const LocalLocator&) = delete;

  // For Ice.Default.Locator of the processes that use it.
  [[nodiscard]] std::string proxy() const { return proxy_; }
  // The proxy of the object registry (well-known objects such as components).
  [[nodiscard]] std::string objectRegistryProxy() const { return objects_; }

  // Waits until `adapterId` is registered; false on timeout.
  bool waitForAdapter(const std::string& adapterId, std::chrono::milliseconds timeout);
  void addObject(const std::shared_ptr<Ice::ObjectPrx>& proxy);

  // The registry's state, shared with its servants.
  struct Table {
    std::mutex mutex;
    std::condition_variable changed;
    std::map<std::string, std::shared_ptr<Ice::ObjectPrx>> adapters;
    std::map<Ice::Identity, std::shared_ptr<Ice::ObjectPrx>> objects;
  };

 private:
  std::shared_ptr<Table> table_;
  std::shared_ptr<Ice::ObjectAdapter> adapter_;
  std::string proxy_;
  std::string objects_;
};

}  // namespace scc::wire

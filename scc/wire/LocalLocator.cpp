#include "scc/wire/LocalLocator.h"
#include "scc/wire/RunSecret.h"

#include <Ice/Locator.h>

#include "scc/wire/RemoteStateOfferer.h"

namespace scc::wire {

namespace {

using Table = LocalLocator::Table;

class RegistryServant : public Ice::LocatorRegistry {
 public:
  explicit RegistryServant(std::shared_ptr<Table> t) : t_(std::move(t)) {}
  void setAdapterDirectProxyAsync(std::string id, std::shared_ptr<Ice::ObjectPrx> proxy,
                                  std::function<void()> response,
                                  std::function<void(std::exception_ptr)>,
                                  const Ice::Current&) override {
    {
      std::lock_guard lock(t_->mutex);
      if (proxy) {
        t_->adapters[id] = proxy;
      } else {
        t_->adapters.erase(id);  // the adapter was deactivated
      }
    }
    t_->changed.notify_all();
    response();
  }
  void setReplicatedAdapterDirectProxyAsync(std::string id, std::string,
                                            std::shared_ptr<Ice::ObjectPrx> proxy,
                                            std::function<void()> response,
                                            std::function<void(std::exception_ptr)> exception,
                                            const Ice::Current& current) override {
    setAdapterDirectProxyAsync(std::move(id), std::move(proxy), std::move(response),
                               std::move(exception), current);
  }
  void setServerProcessProxyAsync(std::string, std::shared_ptr<Ice::ProcessPrx>,
                                  std::function<void()> response,
                                  std::function<void(std::exception_ptr)>,
                                  const Ice::Current&) override {
    response();
  }

 private:
  std::shared_ptr<Table> t_;
};

class LocatorServant : public Ice::Locator {
 public:
  LocatorServant(std::shared_ptr<Table> t, std::shared_ptr<Ice::LocatorRegistryPrx> registry)
      : t_(std::move(t)), registry_(std::move(registry)) {}
  void findObjectByIdAsync(Ice::Identity id,
                           std::function<void(const std::shared_ptr<Ice::ObjectPrx>&)> response,
                           std::function<void(std::exception_ptr)> exception,
                           const Ice::Current&) const override {
    std::shared_ptr<Ice::ObjectPrx> found;
    {
      std::lock_guard lock(t_->mutex);
      auto it = t_->objects.find(id);
      if (it != t_->objects.end()) found = it->second;
    }
    if (!found) {
      exception(std::make_exception_ptr(Ice::ObjectNotFoundException()));
      return;
    }
    response(found);
  }
  void findAdapterByIdAsync(std::string id,
                            std::function<void(const std::shared_ptr<Ice::ObjectPrx>&)> response,
                            std::function<void(std::exception_ptr)> exception,
                            const Ice::Current&) const override {
    std::shared_ptr<Ice::ObjectPrx> found;
    {
      std::lock_guard lock(t_->mutex);
      auto it = t_->adapters.find(id);
      if (it != t_->adapters.end()) found = it->second;
    }
    if (!found) {
      exception(std::make_exception_ptr(Ice::AdapterNotFoundException()));
      return;
    }
    response(found);
  }
  std::shared_ptr<Ice::LocatorRegistryPrx> getRegistry(const Ice::Current&) const override {
    return registry_;
  }

 private:
  std::shared_ptr<Table> t_;
  std::shared_ptr<Ice::LocatorRegistryPrx> registry_;
};

class ObjectsServant : public ObjectRegistry {
 public:
  explicit ObjectsServant(std::shared_ptr<Table> t) : t_(std::move(t)) {}
  void addObject(std::shared_ptr<Ice::ObjectPrx> proxy, const Ice::Current&) override {
    if (!proxy) return;
    {
      std::lock_guard lock(t_->mutex);
      t_->objects[proxy->ice_getIdentity()] = proxy;
    }
    t_->changed.notify_all();
  }
  void removeObject(Ice::Identity id, const Ice::Current&) override {
    std::lock_guard lock(t_->mutex);
    t_->objects.erase(id);
  }

 private:
  std::shared_ptr<Table> t_;
};

}  // namespace

LocalLocator::LocalLocator(std::shared_ptr<Ice::Communicator> communicator,
                           const std::string& endpoints)
    : table_(std::make_shared<Table>()) {
  adapter_ = communicator->createObjectAdapterWithEndpoints("SccLocator", endpoints);
  auto registry = Ice::uncheckedCast<Ice::LocatorRegistryPrx>(
      adapter_->add(secretChecked(std::make_shared<RegistryServant>(table_)),
                    Ice::stringToIdentity("SccLocator/Registry")));
  auto locator = adapter_->add(secretChecked(std::make_shared<LocatorServant>(table_, registry)),
                               Ice::stringToIdentity("SccLocator/Locator"));
  auto objects = adapter_->add(secretChecked(std::make_shared<ObjectsServant>(table_)),
                               Ice::stringToIdentity("SccLocator/Objects"));
  adapter_->activate();
  // The published endpoints carry the port the system chose for "-p 0".
  auto published = adapter_->getPublishedEndpoints();
  proxy_ = communicator->proxyToString(locator->ice_endpoints(published));
  objects_ = communicator->proxyToString(objects->ice_endpoints(published));
}

LocalLocator::~LocalLocator() {
  adapter_->destroy();
}

bool LocalLocator::waitForAdapter(const std::string& adapterId, std::chrono::milliseconds timeout) {
  std::unique_lock lock(table_->mutex);
  return table_->changed.wait_for(lock, timeout,
                                  [&] { return table_->adapters.contains(adapterId); });
}

void LocalLocator::addObject(const std::shared_ptr<Ice::ObjectPrx>& proxy) {
  {
    std::lock_guard lock(table_->mutex);
    table_->objects[proxy->ice_getIdentity()] = proxy;
  }
  table_->changed.notify_all();
}

}  // namespace scc::wire

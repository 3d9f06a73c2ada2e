#include "scc/wire/ComponentServer.h"
#include "scc/wire/RunSecret.h"

#include "scc/model/ProxyCatalog.h"
#include "scc/wire/ComponentKinds.h"

namespace scc::wire {

ComponentServer::ComponentServer(const std::shared_ptr<Ice::Communicator>& communicator,
                                 const runtime::ComponentDirectory& local,
                                 const std::map<std::string, std::string>& names,
                                 const std::string& endpoints) {
  adapter_ = communicator->createObjectAdapterWithEndpoints("", endpoints);
  for (const auto& [identity, key] : names) {
    const model::ProxyInfo* info = model::findProxy(key);
    const ComponentKind* kind = info != nullptr ? findComponentKind(info->component) : nullptr;
    if (kind == nullptr) continue;
    std::shared_ptr<void> component = local.find(key, kind->type);
    if (!component) continue;
    proxies_.push_back(
        adapter_->add(secretChecked(kind->servant(component)), Ice::stringToIdentity(identity)));
    served_.push_back(identity + " (" + std::string(kind->component) + ")");
  }
  adapter_->activate();
}

void ComponentServer::add(const std::shared_ptr<Ice::Object>& servant, const std::string& identity,
                          const std::string& what) {
  proxies_.push_back(adapter_->add(secretChecked(servant), Ice::stringToIdentity(identity)));
  served_.push_back(identity + " (" + what + ")");
}

ComponentServer::~ComponentServer() {
  try {
    adapter_->destroy();
  } catch (const Ice::Exception&) {
    // The communicator went first: its adapters, ours too, are gone already.
  }
}

}  // namespace scc::wire

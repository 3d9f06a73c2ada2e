#pragma once
// Conditions over Ice (Conditions.ice): the servant that lets states of other processes install
// conditions on this process's condition handler, and the ConditionService an offerer's charts
// use for it. The term's $-arguments are resolved where the state is, at installing, as the
// condition handler does in-process; the term is evaluated where the observers are.
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>

#include <Ice/Ice.h>

#include "scc/runtime/Statechart.h"
#include "scc/wire/Conditions.h"

namespace scc::wire {

// The well-known identity under which scc run --sim-offerers serves its condition handler.
inline constexpr const char* kConditionHandlerIdentity = "conditionHandler";

// `local` (the simulation's ConditionHandler) must outlive the servant's adapter and the
// communicator of its proxies (a firing's reply may still come in while it shuts down).
std::shared_ptr<ConditionHandler> makeConditionHandlerServant(runtime::ConditionService& local);

class RemoteConditionService : public runtime::ConditionService {
 public:
  // The handler is `proxy` (by default the well-known object, found through `communicator`'s
  // locator), looked up at the first install, not before: most offerers install no condition.
  // Where nobody serves it (no scc run --sim-offerers behind the locator), installing fails
  // saying so, as it does without observers. The listener for firings goes on `adapter`.
  RemoteConditionService(std::shared_ptr<Ice::Communicator> communicator,
                         std::shared_ptr<Ice::ObjectAdapter> adapter,
                         std::string proxy = kConditionHandlerIdentity,
                         std::chrono::milliseconds timeout = std::chrono::milliseconds(2000));
  ~RemoteConditionService() override;
  RemoteConditionService(const RemoteConditionService&) = delete;
  RemoteConditionService& operator=(const RemoteConditionService&) = delete;

  std::uint64_t install(const runtime::ConditionSpec& spec, const runtime::ConditionOwner& owner,
                        std::function<void()> fire, std::string& error) override;
  void remove(std::uint64_t handle) override;

  // Called by the listener servant (an Ice thread).
  void fired(Ice::Long cookie);

 private:
  // The handler, looked up once; null (with `error` set) where nobody serves it.
  std::shared_ptr<ConditionHandlerPrx> handler(std::string& error);

  std::shared_ptr<Ice::Communicator> communicator_;
  std::string proxy_;
  std::chrono::milliseconds timeout_;
  std::once_flag lookedUp_;
  std::shared_ptr<ConditionHandlerPrx> handler_;  // set once by handler()
  std::string lookupError_;
  std::shared_ptr<Ice::ObjectAdapter> adapter_;
  std::shared_ptr<ConditionListenerPrx> listener_;
  Ice::Identity listenerId_;
  struct Installed {
    std::function<void()> fire;
    Ice::Long remoteHandle = 0;
  };
  std::mutex mutex_;
  std::map<Ice::Long, Installed> installed_;  // by cookie, which is our handle
  Ice::Long nextCookie_ = 1;
};

}  // namespace scc::wire

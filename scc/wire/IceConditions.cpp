#include "scc/wire/IceConditions.h"
#include "scc/wire/RunSecret.h"

#include <atomic>

#include "scc/model/ConditionExpression.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

class ConditionHandlerServant : public ConditionHandler {
 public:
  explicit ConditionHandlerServant(runtime::ConditionService& local) : local_(local) {}

  Ice::Long install(std::string statePath, std::string expression, ConditionParameters parameters,
                    Ice::Long cookie, std::shared_ptr<ConditionListenerPrx> listener,
                    const Ice::Current&) override {
    auto term = model::parseConditionTerm(expression);
    if (!term) throw ConditionRefused("the condition does not parse: " + term.error().message);
    if (!listener) throw ConditionRefused("no listener to tell when the condition fires");
    runtime::ConditionSpec spec{0, expression, std::move(*term)};
    runtime::ConditionOwner owner;
    owner.statePath = std::move(statePath);
    owner.parameter = [&parameters](std::string_view name) -> std::optional<model::Value> {
      auto it = parameters.find(std::string(name));
      if (it == parameters.end()) return std::nullopt;
      return toValue(it->second);
    };
    // Asynchronous, from the handler's dispatcher thread: a slow listener holds up nothing. A
    // listener that is gone for good (its offerer crashed or ended without removing: no such
    // object, or nobody listens at its address) takes its condition with it, so that dead
    // offerers' literals are not evaluated for the rest of the run.
    auto handle = std::make_shared<std::atomic<std::uint64_t>>(0);
    auto fire = [&local = local_, listener, cookie, handle] {
      auto gone = [&local, handle](std::exception_ptr e) {
        try {
          std::rethrow_exception(std::move(e));
        } catch (const Ice::ObjectNotExistException&) {
          local.remove(handle->load());
        } catch (const Ice::ConnectFailedException&) {
          local.remove(handle->load());
        } catch (const Ice::Exception&) {  // NOLINT(bugprone-empty-catch): maybe transient
        }
      };
      try {
        listener->firedAsync(cookie, nullptr, gone);
      } catch (const Ice::CommunicatorDestroyedException&) {  // NOLINT(bugprone-empty-catch)
      }
    };
    std::string error;
    std::uint64_t installed = local_.install(spec, owner, std::move(fire), error);
    if (installed == 0) throw ConditionRefused(error);
    handle->store(installed);
    return static_cast<Ice::Long>(installed);
  }

  void remove(Ice::Long handle, const Ice::Current&) override {
    local_.remove(static_cast<std::uint64_t>(handle));
  }

 private:
  runtime::ConditionService& local_;
};

class ListenerServant : public ConditionListener {
 public:
  explicit ListenerServant(RemoteConditionService& service) : service_(service) {}
  void fired(Ice::Long cookie, const Ice::Current&) override { service_.fired(cookie); }

 private:
  RemoteConditionService& service_;
};

}  // namespace

std::shared_ptr<ConditionHandler> makeConditionHandlerServant(runtime::ConditionService& local) {
  return std::make_shared<ConditionHandlerServant>(local);
}

RemoteConditionService::RemoteConditionService(std::shared_ptr<Ice::Communicator> communicator,
                                               std::shared_ptr<Ice::ObjectAdapter> adapter,
                                               std::string proxy, std::chrono::milliseconds timeout)
    : communicator_(std::move(communicator)),
      proxy_(std::move(proxy)),
      timeout_(timeout),
      adapter_(std::move(adapter)) {
  listenerId_ = Ice::stringToIdentity(Ice::generateUUID());
  listener_ = Ice::uncheckedCast<ConditionListenerPrx>(
      adapter_->add(secretChecked(std::make_shared<ListenerServant>(*this)), listenerId_));
}

std::shared_ptr<ConditionHandlerPrx> RemoteConditionService::handler(std::string& error) {
  std::call_once(lookedUp_, [this] {
    try {
      auto base = communicator_->stringToProxy(proxy_)->ice_invocationTimeout(
          static_cast<int>(timeout_.count()));
      if (auto h = Ice::checkedCast<ConditionHandlerPrx>(base))
        handler_ = h->ice_invocationTimeout(-1);
    } catch (const Ice::Exception& e) {
      lookupError_ = std::string(": ") + e.what();
    }
  });
  if (!handler_) {
    error =
        "no observers run here, and no process serves conditions to this one (scc run "
        "--sim-offerers does)" +
        lookupError_;
  }
  return handler_;
}

RemoteConditionService::~RemoteConditionService() {
  try {
    adapter_->remove(listenerId_);
  } catch (const Ice::Exception&) {  // NOLINT(bugprone-empty-catch): the adapter went first
  }
}

std::uint64_t RemoteConditionService::install(const runtime::ConditionSpec& spec,
                                              const runtime::ConditionOwner& owner,
                                              std::function<void()> fire, std::string& error) {
  ConditionParameters parameters;
  for (const model::Literal& lit : spec.term.literals) {
    for (const model::LiteralArgument& a : lit.args) {
      if (a.kind != model::LiteralArgument::Kind::Parameter) continue;
      std::optional<model::Value> v = owner.parameter ? owner.parameter(a.text) : std::nullopt;
      if (v) parameters[a.text] = toIce(*v);  // a missing one: the handler names it
    }
  }
  std::shared_ptr<ConditionHandlerPrx> handlerPrx = handler(error);
  if (!handlerPrx) return 0;
  Ice::Long cookie = 0;
  {
    std::lock_guard lock(mutex_);
    cookie = nextCookie_++;
    installed_[cookie].fire = std::move(fire);  // before the call: it may fire at once
  }
  try {
    Ice::Long handle =
        handlerPrx->install(owner.statePath, spec.expression, parameters, cookie, listener_);
    bool removed = false;
    {
      std::lock_guard lock(mutex_);
      auto it = installed_.find(cookie);
      removed = it == installed_.end();  // the state was left while we installed
      if (!removed) it->second.remoteHandle = handle;
    }
    if (removed) handlerPrx->removeAsync(handle);
    return static_cast<std::uint64_t>(cookie);
  } catch (const ConditionRefused& e) {
    error = e.reason;
  } catch (const Ice::Exception& e) {
    error = std::string("the condition handler over Ice did not answer: ") + e.what();
  }
  std::lock_guard lock(mutex_);
  installed_.erase(cookie);
  return 0;
}

void RemoteConditionService::remove(std::uint64_t handle) {
  Ice::Long remote = 0;
  {
    std::lock_guard lock(mutex_);
    auto it = installed_.find(static_cast<Ice::Long>(handle));
    if (it == installed_.end()) return;
    remote = it->second.remoteHandle;
    installed_.erase(it);
  }
  try {
    handler_->removeAsync(remote);   // fire and forget: a firing still on its way finds no cookie
  } catch (const Ice::Exception&) {  // NOLINT(bugprone-empty-catch): the handler is gone
  }
}

void RemoteConditionService::fired(Ice::Long cookie) {
  std::function<void()> fire;
  {
    std::lock_guard lock(mutex_);
    auto it = installed_.find(cookie);
    if (it == installed_.end()) return;  // removed meanwhile: the state was left
    fire = it->second.fire;
  }
  fire();  // posts for the visit that installed it (Statechart::postForVisit)
}

}  // namespace scc::wire

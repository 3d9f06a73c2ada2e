#include "scc/wire/IceRemoteStates.h"
#include "scc/wire/RunSecret.h"

#include "scc/wire/IceSetup.h"
#include "scc/wire/IceValues.h"

namespace scc::wire {

namespace {

class CallbackServant : public VisitCallback {
 public:
  CallbackServant(IceRemoteStates& owner, std::shared_ptr<IceRemoteStates::Life> life)
      : owner_(owner), life_(std::move(life)) {}
  void finished(long long visit, std::string event, Params outputs, std::string reason,
                const Ice::Current&) override {
    std::shared_lock lock(life_->mutex);
    if (life_->alive) owner_.finished(visit, event, outputs, reason);
  }
  void progress(long long visit, Ice::StringSeq active, const Ice::Current&) override {
    std::shared_lock lock(life_->mutex);
    if (life_->alive) owner_.progress(visit, std::move(active));
  }

 private:
  IceRemoteStates& owner_;
  std::shared_ptr<IceRemoteStates::Life> life_;
};

std::string describe(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const Ice::Exception& ex) {
    return ex.ice_id();
  } catch (const std::exception& ex) {
    return ex.what();
  } catch (...) {
    return "unknown error";
  }
}

// A connection that could not be made (the offerer is not up yet, or restarting): worth a retry.
bool isUnreachable(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const Ice::ConnectFailedException&) {
    return true;
  } catch (const Ice::ConnectTimeoutException&) {
    return true;
  } catch (const Ice::NoEndpointException&) {
    return true;
  } catch (const Ice::NotRegisteredException&) {
    return true;
  } catch (const Ice::SocketException&) {
    return true;
  } catch (...) {
    return false;
  }
}

constexpr auto kRetryInterval = std::chrono::milliseconds(5);

}  // namespace

IceRemoteStates::IceRemoteStates(std::shared_ptr<Ice::Communicator> communicator,
                                 std::set<std::string> remoteGroups)
    : communicator_(std::move(communicator)), groups_(std::move(remoteGroups)) {
  adapter_ =
      communicator_->createObjectAdapter("");  // no endpoints: reached over our own connections
  callback_ = Ice::uncheckedCast<VisitCallbackPrx>(
      adapter_->addWithUUID(secretChecked(std::make_shared<CallbackServant>(*this, life_))));
  adapter_->activate();
}

IceRemoteStates::~IceRemoteStates() {
  {
    // Ice may still call back (a connection closing, a late reply): from here on those calls
    // find us gone; one in progress finishes first.
    std::unique_lock lock(life_->mutex);
    life_->alive = false;
  }
  retries_.shutdown();
  std::map<std::uint64_t, Visit> open;
  {
    std::lock_guard lock(mutex_);
    open.swap(visits_);
  }
  for (auto& [handle, v] : open) {
    if (v.connection) {
      try {
        proxyFor(v.group)
            ->ice_fixed(v.connection)
            ->breakVisitAsync(static_cast<std::int64_t>(handle), nullptr,
                              [](std::exception_ptr) {});
      } catch (const Ice::Exception&) {
      }
    }
  }
  adapter_->destroy();
}

void IceRemoteStates::setProxy(const std::string& group, const std::string& proxy) {
  std::lock_guard lock(mutex_);
  groups_.insert(group);
  proxies_[group] = Ice::uncheckedCast<RemoteStateOffererPrx>(communicator_->stringToProxy(proxy));
}

std::shared_ptr<RemoteStateOffererPrx> IceRemoteStates::proxyFor(const std::string& group) {
  std::lock_guard lock(mutex_);
  auto& p = proxies_[group];
  if (!p)
    p = Ice::uncheckedCast<RemoteStateOffererPrx>(
        communicator_->stringToProxy(offererProxy(group)));
  return p;
}

std::uint64_t IceRemoteStates::enter(const std::string& group, const std::string& state,
                                     const Parameters& inputs, Done done) {
  return enterWatched(group, state, inputs, std::move(done), {});
}

std::uint64_t IceRemoteStates::enterWatched(const std::string& group, const std::string& state,
                                            const Parameters& inputs, Done done,
                                            const Progress& progress) {
  std::uint64_t handle = 0;
  Params encoded = encodeParams(inputs);
  auto tooLarge = overMessageLimit(encoded, *communicator_,
                                   "the inputs of state '" + group + "::" + state + "'");
  {
    std::lock_guard lock(mutex_);
    handle = ++next_;
    auto it = visits_
                  .emplace(handle, Visit{group, state, std::move(encoded), std::move(done), nullptr,
                                         std::chrono::steady_clock::now() + reconnectTimeout_})
                  .first;
    it->second.progress = progress;
  }
  if (tooLarge) {
    // Not from inside enter(): the caller is still entering the state.
    retries_.schedule(std::chrono::milliseconds(0), guarded([this, handle, why = *tooLarge] {
                        end(handle, "Failure", {}, why);
                      }));
    return handle;
  }
  attempt(handle);
  return handle;
}

void IceRemoteStates::attempt(std::uint64_t handle) {
  std::string group;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;  // broken while it waited
    group = it->second.group;
  }
  auto prx = proxyFor(group);
  auto failed = [this, handle](std::exception_ptr e) {
    if (isUnreachable(e)) {
      retryOrFail(handle, describe(e));
    } else {
      end(handle, "Failure", {}, "cannot reach the offerer: " + describe(e));
    }
  };
  try {
    getConnection(prx, handle, group, failed);
  } catch (const Ice::Exception&) {
    // Ice reports a connection that fails at once (a dead offerer's port) by throwing here.
    failed(std::current_exception());
  }
}

void IceRemoteStates::getConnection(const std::shared_ptr<RemoteStateOffererPrx>& prx,
                                    std::uint64_t handle, const std::string& group,
                                    const std::function<void(std::exception_ptr)>& failed) {
  prx->ice_getConnectionAsync(
      guarded([this, handle, group](std::shared_ptr<Ice::Connection> connection) {
        if (!connection) {
          retryOrFail(handle, "no connection");
          return;
        }
        try {
          connection->throwException();  // throws if it is closed
        } catch (const Ice::LocalException& e) {
          // The proxy still holds the connection of an offerer that died: a new proxy
          // resolves the group again (the restarted offerer) instead of using it.
          forgetProxy(group);
          retryOrFail(handle, e.ice_id());
          return;
        }
        sendEnter(handle, connection);
      }),
      guarded([failed](std::exception_ptr e) { failed(e); }));
}

void IceRemoteStates::sendEnter(std::uint64_t handle,
                                const std::shared_ptr<Ice::Connection>& connection) {
  std::string group, state;
  Params inputs;
  bool watch = false;
  Ice::optional<bool> progress;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;
    it->second.connection = connection;
    group = it->second.group;
    state = it->second.state;
    inputs = it->second.inputs;
    if (it->second.progress) progress = true;
    watch = watched_.insert(connection.get()).second;
  }
  if (watch) {
    connection->setAdapter(adapter_);  // finished() comes back over this connection
    connection->setCloseCallback(
        guarded([this](const std::shared_ptr<Ice::Connection>& c) { connectionClosed(c); }));
  }
  proxyFor(group)
      ->ice_fixed(connection)
      ->enterAsync(static_cast<std::int64_t>(handle), state, inputs, callback_, progress,
                   guarded([this, handle, connection] {
                     std::lock_guard lock(mutex_);
                     auto it = visits_.find(handle);
                     if (it != visits_.end() && it->second.connection == connection)
                       it->second.acknowledged = true;
                   }),
                   guarded([this, handle, group, connection](std::exception_ptr e) {
                     if (!sendAgain(handle, connection)) {
                       end(handle, "Failure", {},
                           "the offerer of group '" + group + "' failed: " + describe(e));
                     }
                   }));
}

// An entry sent on a connection that then closed before the offerer answered it: the offerer
// died before it ran the entry, or the connection was already dead when it was sent (its
// process died a moment ago, before this side noticed). Either way the offerer being
// restarted gets it, once; a second loss is a Failure (a state that kills its offerer while
// it is entered must not kill every restart).
bool IceRemoteStates::sendAgain(std::uint64_t handle,
                                const std::shared_ptr<Ice::Connection>& connection) {
  std::string group;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return true;                  // over already
    if (it->second.connection != connection) return true;  // handled by the other report
    if (it->second.acknowledged || it->second.resent) return false;
    it->second.resent = true;
    it->second.connection = nullptr;
    group = it->second.group;
  }
  forgetProxy(group);
  retryOrFail(handle, "the connection was lost before the offerer answered");
  return true;
}

void IceRemoteStates::retryOrFail(std::uint64_t handle, const std::string& why) {
  std::string group;
  bool retry = false;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;
    group = it->second.group;
    retry = std::chrono::steady_clock::now() + kRetryInterval < it->second.deadline;
  }
  if (retry) {
    retries_.schedule(kRetryInterval, guarded([this, handle] { attempt(handle); }));
    return;
  }
  end(handle, "Failure", {},
      "the offerer of group '" + group + "' (" + offererName(group) + ") is not reachable: " + why);
}

void IceRemoteStates::forgetProxy(const std::string& group) {
  std::lock_guard lock(mutex_);
  auto it = proxies_.find(group);
  if (it == proxies_.end() || !it->second) return;
  // Same address, but a new proxy object: it has no connection cached.
  it->second = Ice::uncheckedCast<RemoteStateOffererPrx>(
      communicator_->stringToProxy(communicator_->proxyToString(it->second)));
}

void IceRemoteStates::connectionClosed(const std::shared_ptr<Ice::Connection>& connection) {
  std::vector<std::pair<std::uint64_t, std::string>> lost;
  {
    std::lock_guard lock(mutex_);
    watched_.erase(connection.get());
    for (const auto& [handle, v] : visits_) {
      if (v.connection == connection) lost.emplace_back(handle, v.group);
    }
  }
  for (const auto& [handle, group] : lost)
    forgetProxy(group);
  for (const auto& [handle, group] : lost) {
    if (sendAgain(handle, connection)) continue;
    end(handle, "Failure", {},
        "the offerer of group '" + group + "' died (its connection was lost)");
  }
}

void IceRemoteStates::finished(long long visit, const std::string& event, const Params& outputs,
                               const std::string& reason) {
  std::string error;
  Parameters values = decodeParams(outputs, error);
  if (!error.empty()) {
    end(static_cast<std::uint64_t>(visit), "Failure", {}, "bad output from the offerer: " + error);
    return;
  }
  end(static_cast<std::uint64_t>(visit), event, std::move(values), reason);
}

void IceRemoteStates::progress(long long visit, std::vector<std::string> active) {
  Progress tell;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(static_cast<std::uint64_t>(visit));
    if (it == visits_.end()) return;  // over: a report that crossed the end
    tell = it->second.progress;
  }
  if (tell) tell(std::move(active));
}

void IceRemoteStates::end(std::uint64_t handle, const std::string& event, Parameters outputs,
                          const std::string& reason) {
  Done done;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;  // ended or broken already: done is called once
    done = std::move(it->second.done);
    visits_.erase(it);
  }
  done(event, std::move(outputs), reason);
}

void IceRemoteStates::breakVisit(std::uint64_t handle) {
  std::string group;
  std::shared_ptr<Ice::Connection> connection;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end()) return;
    group = it->second.group;
    connection = it->second.connection;
    visits_.erase(it);
  }
  if (!connection) return;  // never sent: nothing runs there
  proxyFor(group)
      ->ice_fixed(connection)
      ->breakVisitAsync(static_cast<std::int64_t>(handle), nullptr, [](std::exception_ptr) {});
}

bool IceRemoteStates::sendEvent(std::uint64_t handle, const std::string& event,
                                const Parameters& params) {
  std::string group;
  std::shared_ptr<Ice::Connection> connection;
  {
    std::lock_guard lock(mutex_);
    auto it = visits_.find(handle);
    if (it == visits_.end() || !it->second.connection) return false;
    group = it->second.group;
    connection = it->second.connection;
  }
  try {
    return proxyFor(group)
        ->ice_fixed(connection)
        ->sendEvent(static_cast<std::int64_t>(handle), event, encodeParams(params));
  } catch (const Ice::Exception&) {
    return false;  // the offerer went away: the visit's Failure is on its way
  }
}

std::size_t IceRemoteStates::openVisits() const {
  std::lock_guard lock(mutex_);
  return visits_.size();
}

}  // namespace scc::wire

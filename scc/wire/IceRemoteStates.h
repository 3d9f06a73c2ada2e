#pragma once
// runtime::RemoteStates over Ice (the caller's side of paper 3.3.7): one offerer proxy per
// remote group, a bidirectional callback adapter for finished(), and death detection from the
// connection: when an offerer's process dies its connection closes, and every visit that was
// on it ends in Failure at once (no time-out to wait for).
#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <shared_mutex>
#include <string>

#include <Ice/Ice.h>

#include "scc/runtime/RemoteStates.h"
#include "scc/runtime/TimerService.h"
#include "scc/wire/RemoteStateOfferer.h"

namespace scc::wire {

class IceRemoteStates : public runtime::RemoteStates {
 public:
  // `remoteGroups`: the groups whose states run elsewhere; their offerers are found through
  // the communicator's locator (offererProxy()) unless setProxy() names one.
  IceRemoteStates(std::shared_ptr<Ice::Communicator> communicator,
                  std::set<std::string> remoteGroups);
  ~IceRemoteStates() override;
  IceRemoteStates(const IceRemoteStates&) = delete;
  IceRemoteStates& operator=(const IceRemoteStates&) = delete;

  void setProxy(const std::string& group, const std::string& proxy);
  // How long an entry waits for an offerer that is not reachable (starting, restarting)
  // before it is a Failure.
  void setReconnectTimeout(std::chrono::milliseconds t) { reconnectTimeout_ = t; }

  [[nodiscard]] bool isRemote(const std::string& group) const override {
    return groups_.contains(group);
  }
  std::uint64_t enter(const std::string& group, const std::string& state, const Parameters& inputs,
                      Done done) override;
  // The offerer is asked to report the visit's active states (progress()).
  std::uint64_t enterWatched(const std::string& group, const std::string& state,
                             const Parameters& inputs, Done done,
                             const Progress& progress) override;
  void breakVisit(std::uint64_t handle) override;
  // Sends an event to a remote instance (its top state, as raised by its active substate).
  // False if the visit is over here; the offerer drops it if it is over there.
  bool sendEvent(std::uint64_t handle, const std::string& event, const Parameters& params);
  [[nodiscard]] std::size_t openVisits() const;

  // Whether this object still takes Ice's callbacks; shared with every callback it hands out.
  struct Life {
    std::shared_mutex mutex;
    bool alive = true;
  };

  // Called by the callback servant.
  void finished(long long visit, const std::string& event, const Params& outputs,
                const std::string& reason);
  void progress(long long visit, std::vector<std::string> active);

 private:
  struct Visit {
    std::string group;
    std::string state;
    Params inputs;
    Done done;
    std::shared_ptr<Ice::Connection> connection;  // set once the entry is sent
    std::chrono::steady_clock::time_point deadline;
    bool acknowledged = false;  // the offerer answered the entry
    bool resent = false;        // sent again after a lost connection (sendAgain)
    Progress progress;          // set for a watched visit
  };
  void attempt(std::uint64_t handle);
  void getConnection(const std::shared_ptr<RemoteStateOffererPrx>& prx, std::uint64_t handle,
                     const std::string& group,
                     const std::function<void(std::exception_ptr)>& failed);
  void sendEnter(std::uint64_t handle, const std::shared_ptr<Ice::Connection>& connection);
  void retryOrFail(std::uint64_t handle, const std::string& why);
  bool sendAgain(std::uint64_t handle, const std::shared_ptr<Ice::Connection>& connection);
  void connectionClosed(const std::shared_ptr<Ice::Connection>& connection);
  void end(std::uint64_t handle, const std::string& event, Parameters outputs,
           const std::string& reason);
  std::shared_ptr<RemoteStateOffererPrx> proxyFor(const std::string& group);
  // Replaces the group's proxy by a fresh one (after its connection closed).
  void forgetProxy(const std::string& group);
  // Wraps a callback for Ice so that it does nothing once this object is being destroyed.
  template <typename F>
  auto guarded(F f) {
    return [life = life_, f = std::move(f)](auto&&... args) {
      std::shared_lock lock(life->mutex);
      if (life->alive) f(std::forward<decltype(args)>(args)...);
    };
  }

  std::shared_ptr<Life> life_ = std::make_shared<Life>();
  std::shared_ptr<Ice::Communicator> communicator_;
  std::set<std::string> groups_;
  std::chrono::milliseconds reconnectTimeout_{10000};
  std::shared_ptr<Ice::ObjectAdapter> adapter_;
  std::shared_ptr<VisitCallbackPrx> callback_;

  mutable std::mutex mutex_;
  std::map<std::string, std::shared_ptr<RemoteStateOffererPrx>> proxies_;
  std::set<Ice::Connection*> watched_;
  std::uint64_t next_ = 0;
  std::map<std::uint64_t, Visit> visits_;
  runtime::TimerService retries_;  // declared last: stopped first
};

}  // namespace scc::wire

#pragma once
// The RemoteStateOfferer of one group (paper 3.3.7), as an Ice servant: each enter() is a
// visit run by a VisitRunner (its own Statechart with the requested state on top); the end
// goes back to the caller's callback over the caller's own connection. Visits are kept per
// connection: when a caller's connection closes (its process died) its visits are broken,
// so their onBreak runs and nothing of them is left.
#include <atomic>
#include <condition_variable>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <vector>

#include <Ice/Ice.h>

#include "scc/runtime/VisitRunner.h"
#include "scc/wire/RemoteStateOfferer.h"
#include "scc/wire/VisitProgress.h"

namespace scc::wire {

class OffererServant : public RemoteStateOfferer {
 public:
  OffererServant(std::string group, std::vector<std::string> publicStates,
                 runtime::VisitRunner& runner);

  std::string groupName(const Ice::Current&) override { return group_; }
  Ice::StringSeq publicStates(const Ice::Current&) override { return states_; }
  void enter(long long visit, std::string state, Params inputs,
             std::shared_ptr<VisitCallbackPrx> callback, Ice::optional<bool> watch,
             const Ice::Current& current) override;
  void breakVisit(long long visit, const Ice::Current& current) override;
  bool sendEvent(long long visit, std::string event, Params params,
                 const Ice::Current& current) override;
  void ping(const Ice::Current&) override {}
  // Refuses a reply over Ice.MessageSizeMax before making it (Ice would refuse it only after).
  Ice::ByteSeq echo(Ice::ByteSeq payload, int replyBytes, const Ice::Current& current) override;

  // While suspended (a component it needs is gone) entries wait until it resumes.
  void setSuspended(bool suspended);
  [[nodiscard]] std::size_t activeVisits() const;

 private:
  static constexpr std::uint64_t kStarting = 0;  // the visit's handle while runner.enter runs
  struct Caller {
    std::map<std::int64_t, std::uint64_t> visits;  // caller's id -> runner handle
    std::set<std::int64_t> brokenEarly;            // breakVisit overtook its enter
  };
  // The caller of `current`, made on its first request (with the close callback that breaks
  // its visits when it goes). Under mutex_.
  Caller& callerOf(const Ice::Current& current);
  void callerGone(Ice::Connection* connection);
  void visitEnded(Ice::Connection* connection, long long visit);

  std::string group_;
  Ice::StringSeq states_;
  runtime::VisitRunner& runner_;
  mutable std::mutex mutex_;
  std::condition_variable resumed_;
  bool suspended_ = false;
  std::map<Ice::Connection*, Caller> callers_;
  VisitProgress progress_;  // last: its thread stops first
};

}  // namespace scc::wire

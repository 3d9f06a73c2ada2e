#include "scc/wire/OffererServant.h"

#include <algorithm>

#include "scc/wire/IceValues.h"

namespace scc::wire {

OffererServant::OffererServant(std::string group, std::vector<std::string> publicStates,
                               runtime::VisitRunner& runner)
    : group_(std::move(group)), states_(std::move(publicStates)), runner_(runner) {}

void OffererServant::enter(long long visit, std::string state, Params inputs,
                           std::shared_ptr<VisitCallbackPrx> callback, Ice::optional<bool> watch,
                           const Ice::Current& current) {
  Ice::Connection* con = current.con.get();
  // A caller that does not say where the end goes, or that reuses the id of a visit it still
  // runs, is refused: its call fails, and nothing it already runs is touched.
  if (!callback) {
    throw Ice::UnknownException(__FILE__, __LINE__,
                                "enter of visit " + std::to_string(visit) + " without a callback");
  }
  auto reply =
      callback->ice_fixed(current.con);  // bidirectional: back over the caller's connection
  {
    std::unique_lock lock(mutex_);
    resumed_.wait(lock, [this] { return !suspended_; });
    Caller& caller = callerOf(current);
    if (caller.brokenEarly.erase(visit) != 0) return;
    if (!caller.visits.try_emplace(visit, kStarting).second) {
      throw Ice::UnknownException(
          __FILE__, __LINE__,
          "visit " + std::to_string(visit) + " is already running for this caller; entered again");
    }
  }
  std::string error;
  runtime::RemoteStates::Parameters values = decodeParams(inputs, error);
  auto communicator = current.adapter->getCommunicator();
  auto done = [this, con, visit, reply, communicator, state](
                  const std::string& event, runtime::RemoteStates::Parameters outputs,
                  const std::string& reason) {
    visitEnded(con, visit);
    Params encoded = encodeParams(outputs);
    if (auto tooLarge = overMessageLimit(encoded, *communicator,
                                         "the outputs of state '" + group_ + "::" + state + "'")) {
      reply->finishedAsync(visit, "Failure", {}, *tooLarge, nullptr, [](std::exception_ptr) {});
      return;
    }
    reply->finishedAsync(visit, event, encoded, reason, nullptr, [](std::exception_ptr) {});
  };
  if (!error.empty()) {
    done("Failure", {}, "state '" + group_ + "::" + state + "': bad input: " + error);
    return;
  }
  std::uint64_t handle = watch.value_or(false) ? runner_.enterWatched(group_, state, values, done,
                                                                      progress_.watch(reply, visit))
                                               : runner_.enter(group_, state, values, done);
  bool breakNow = false;
  {
    std::lock_guard lock(mutex_);
    auto c = callers_.find(con);
    if (c == callers_.end()) {
      breakNow = true;  // the caller went away while it started
    } else if (auto v = c->second.visits.find(visit); v != c->second.visits.end()) {
      if (c->second.brokenEarly.erase(visit) != 0) {
        c->second.visits.erase(v);
        breakNow = true;
      } else {
        v->second = handle;
      }
    }
  }
  if (breakNow) runner_.breakVisit(handle);
}

void OffererServant::visitEnded(Ice::Connection* con, long long visit) {
  std::lock_guard lock(mutex_);
  auto c = callers_.find(con);
  if (c != callers_.end()) c->second.visits.erase(visit);
}

void OffererServant::breakVisit(long long visit, const Ice::Current& current) {
  std::uint64_t handle = kStarting;
  {
    std::lock_guard lock(mutex_);
    Caller& c = callerOf(current);
    auto v = c.visits.find(visit);
    if (v == c.visits.end() || v->second == kStarting) {
      // Not started yet (or starting): enter() sees this and breaks it itself. A visit that
      // already ended leaves a stale id here, bounded by the caller's breaks of ended visits.
      if (v != c.visits.end() || c.brokenEarly.size() < 4096) c.brokenEarly.insert(visit);
      return;
    }
    handle = v->second;
    c.visits.erase(v);
  }
  runner_.breakVisit(handle);
}

bool OffererServant::sendEvent(long long visit, std::string event, Params params,
                               const Ice::Current& current) {
  std::uint64_t handle = kStarting;
  {
    std::lock_guard lock(mutex_);
    auto c = callers_.find(current.con.get());
    if (c == callers_.end()) return false;
    auto v = c->second.visits.find(visit);
    if (v == c->second.visits.end() || v->second == kStarting) return false;
    handle = v->second;
  }
  std::string error;
  auto values = decodeParams(params, error);
  if (!error.empty()) return false;
  return runner_.post(handle, event, std::move(values));
}

OffererServant::Caller& OffererServant::callerOf(const Ice::Current& current) {
  auto [it, fresh] = callers_.try_emplace(current.con.get());
  if (fresh) {
    current.con->setCloseCallback(
        [this](const std::shared_ptr<Ice::Connection>& c) { callerGone(c.get()); });
  }
  return it->second;
}

Ice::ByteSeq OffererServant::echo(Ice::ByteSeq /*payload*/, int replyBytes,
                                  const Ice::Current& current) {
  const auto bytes = static_cast<std::size_t>(std::max(replyBytes, 0));
  const std::size_t limit = messageSizeLimit(*current.adapter->getCommunicator());
  if (limit != 0 && bytes > limit) {
    throw Ice::MemoryLimitException(
        __FILE__, __LINE__,
        "echo: a reply of " + std::to_string(bytes) + " bytes is over Ice.MessageSizeMax");
  }
  return Ice::ByteSeq(bytes);
}

void OffererServant::callerGone(Ice::Connection* con) {
  std::vector<std::uint64_t> handles;
  {
    std::lock_guard lock(mutex_);
    auto c = callers_.find(con);
    if (c == callers_.end()) return;
    for (const auto& [visit, handle] : c->second.visits) {
      if (handle != kStarting) handles.push_back(handle);
    }
    callers_.erase(c);
  }
  for (std::uint64_t h : handles)
    runner_.breakVisit(h);
}

void OffererServant::setSuspended(bool suspended) {
  {
    std::lock_guard lock(mutex_);
    suspended_ = suspended;
  }
  resumed_.notify_all();
}

std::size_t OffererServant::activeVisits() const {
  std::lock_guard lock(mutex_);
  std::size_t n = 0;
  for (const auto& [con, c] : callers_)
    n += c.visits.size();
  return n;
}

}  // namespace scc::wire

#pragma once
// The offerer's side of a watched visit (RemoteStateOfferer::enter with `watch`): the visit's
// chart reports its active states on every change (VisitRunner), which may be a million times a
// second; the caller is told the newest of them at most every 100 ms, by one thread for all
// visits, so that a fast visit sends no more than a slow one and never waits for the wire.
#include <condition_variable>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "scc/runtime/RemoteStates.h"
#include "scc/wire/RemoteStateOfferer.h"

namespace scc::wire {

class VisitProgress {
 public:
  VisitProgress() = default;
  ~VisitProgress();  // stops the sending thread
  VisitProgress(const VisitProgress&) = delete;
  VisitProgress& operator=(const VisitProgress&) = delete;

  // What the visit's chart is to call (runtime::VisitRunner::enterWatched); `reply` is told
  // progress(visit, ...). The visit is forgotten once the returned function is gone (its
  // chart destroyed) and its last report sent.
  runtime::RemoteStates::Progress watch(std::shared_ptr<VisitCallbackPrx> reply, long long visit);

  static constexpr auto kEvery = std::chrono::milliseconds(100);

 private:
  struct Slot {
    std::shared_ptr<VisitCallbackPrx> reply;
    long long visit = 0;
    std::mutex mutex;
    std::vector<std::string> active;
    bool changed = false;
  };
  void run();

  std::mutex mutex_;
  std::condition_variable wake_;
  bool quit_ = false;
  std::vector<std::shared_ptr<Slot>> slots_;
  std::thread thread_;  // started by the first watch()
};

}  // namespace scc::wire

#include "scc/wire/VisitProgress.h"

#include <algorithm>

namespace scc::wire {

VisitProgress::~VisitProgress() {
  {
    std::lock_guard lock(mutex_);
    quit_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

runtime::RemoteStates::Progress VisitProgress::watch(std::shared_ptr<VisitCallbackPrx> reply,
                                                     long long visit) {
  auto slot = std::make_shared<Slot>();
  slot->reply = std::move(reply);
  slot->visit = visit;
  {
    std::lock_guard lock(mutex_);
    slots_.push_back(slot);
    if (!thread_.joinable()) thread_ = std::thread([this] { run(); });
  }
  return [slot](std::vector<std::string> active) {
    std::lock_guard lock(slot->mutex);
    slot->active = std::move(active);
    slot->changed = true;
  };
}

void VisitProgress::run() {
  std::unique_lock lock(mutex_);
  while (!wake_.wait_for(lock, kEvery, [this] { return quit_; })) {
    std::vector<std::shared_ptr<Slot>> slots = slots_;
    // A slot only this list holds belongs to a visit whose chart is gone: after this last
    // report nothing changes it any more.
    std::erase_if(slots_, [](const std::shared_ptr<Slot>& s) { return s.use_count() == 2; });
    lock.unlock();
    for (const std::shared_ptr<Slot>& s : slots) {
      std::vector<std::string> active;
      {
        std::lock_guard slotLock(s->mutex);
        if (!s->changed) continue;
        active = s->active;
        s->changed = false;
      }
      try {
        s->reply->progressAsync(s->visit, active, nullptr, [](std::exception_ptr) {});
      } catch (const Ice::Exception&) {
        // The caller's connection or this communicator is going: its visits end anyway.
      }
    }
    slots.clear();
    lock.lock();
  }
}

}  // namespace scc::wire

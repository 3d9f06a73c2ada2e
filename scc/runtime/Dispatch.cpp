#include "scc/runtime/Dispatch.h"

#include <algorithm>
#include <mutex>
#include <thread>

namespace scc::runtime {

__thread DispatchState* gDispatchState = nullptr;

namespace {

// Every thread's DispatchState, so that a chart's destructor can wait for the threads still
// inside it. Never destroyed: threads may post after static destruction began.
struct ThreadList {
  std::mutex mutex;
  std::vector<const DispatchState*> threads;
};
ThreadList& threadList() {
  static auto* list = new ThreadList;  // NOLINT(cppcoreguidelines-owning-memory)
  return *list;
}

// Owns the thread's DispatchState: takes it off the list and frees it when the thread exits.
struct Registration {
  DispatchState* state = nullptr;
  Registration() = default;
  Registration(const Registration&) = delete;
  Registration& operator=(const Registration&) = delete;
  ~Registration() {
    if (state == nullptr) return;
    ThreadList& list = threadList();
    {
      std::lock_guard lock(list.mutex);
      list.threads.erase(std::remove(list.threads.begin(), list.threads.end(), state),
                         list.threads.end());
    }
    gDispatchState = nullptr;
    delete state;  // NOLINT(cppcoreguidelines-owning-memory)
  }
};
thread_local Registration tRegistration;

}  // namespace

DispatchState& createDispatchState() {
  auto* ds = new DispatchState;  // NOLINT(cppcoreguidelines-owning-memory): tRegistration owns it
  ThreadList& list = threadList();
  {
    std::lock_guard lock(list.mutex);
    list.threads.push_back(ds);
  }
  tRegistration.state = ds;
  gDispatchState = ds;
  return *ds;
}

void waitForThreadsInside(const Statechart* chart) {
  ThreadList& list = threadList();
  while (true) {
    {
      std::lock_guard lock(list.mutex);
      if (std::none_of(list.threads.begin(), list.threads.end(), [chart](const DispatchState* s) {
            return s->inside.load(std::memory_order_acquire) == chart;
          })) {
        return;
      }
    }
    std::this_thread::yield();
  }
}

}  // namespace scc::runtime

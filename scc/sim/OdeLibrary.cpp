#include "scc/sim/OdeLibrary.h"

#include <ode/ode.h>

namespace scc::sim {

namespace {

struct Library {
  Library() { dInitODE2(0); }
  ~Library() { dCloseODE(); }
};

std::mutex& odeMutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace

std::unique_lock<std::mutex> lockOde() {
  static Library library;  // initialised once, thread-safe (C++11 statics); closed at exit
  std::unique_lock lock(odeMutex());
  // Collision needs per-thread data; without ODE's TLS option it is shared, which the lock covers.
  thread_local bool threadReady = false;
  if (!threadReady) {
    dAllocateODEDataForThread(dAllocateMaskAll);
    threadReady = true;
  }
  return lock;
}

}  // namespace scc::sim

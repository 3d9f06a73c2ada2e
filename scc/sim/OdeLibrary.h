#pragma once
// ODE's process-wide state: dInitODE2/dCloseODE once per process, the per-thread collision data,
// and one lock. ODE keeps globals (its random generator, collider caches without TLS), so every
// World holds this lock while it touches ODE: worlds in one process step one at a time, which
// also makes each world's random sequence its own (see World.h, determinism).
#include <mutex>

namespace scc::sim {

// Locks ODE for the calling thread, initialising the library (first call in the process) and the
// thread's collision data (first call on a thread) as needed.
[[nodiscard]] std::unique_lock<std::mutex> lockOde();

}  // namespace scc::sim

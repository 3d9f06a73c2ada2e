#pragma once
// A pair of fences for a Dekker-style handshake where one side runs on every event and the other
// rarely: the light fence costs nothing but a compiler barrier, the heavy one a membarrier(2)
// system call that makes every running thread of the process execute a full memory barrier.
// Used by LevelMutex so that releasing a level's lock is a plain store, not a locked exchange
// (folly's asymmetricLightBarrier/asymmetricHeavyBarrier; liburcu's "membarrier" flavour).
//
// Guarantee: thread A does `store X; lightFence(); load Y`, thread B does `store Y;
// heavyFence(); load X`. Then A sees B's Y or B sees A's X (or both), never neither.
//
// Where membarrier's private expedited command is missing (a kernel before 4.14, or a seccomp
// filter that refuses it), asymmetricFencesAvailable() is false and heavyFence() does nothing:
// callers must then make both sides sequentially consistent atomics (LevelMutex does).
#include <atomic>

namespace scc::runtime {

namespace detail {
// Set when the runtime library is loaded, before any statechart exists. Until then it reads
// false (zero-initialised), which is the safe answer.
extern const bool gMembarrier;
}  // namespace detail

inline bool asymmetricFencesAvailable() {
  return detail::gMembarrier;
}

inline void lightFence() {
  std::atomic_signal_fence(std::memory_order_seq_cst);
}

void heavyFence();

}  // namespace scc::runtime

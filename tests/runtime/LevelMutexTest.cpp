// The level lock's handshake (LevelMutex.h): a poster that counts its event and then fails to
// take the lock must be seen by the holder's release, whether the release is a plain store
// (membarrier available) or a locked exchange (SCC_NO_MEMBARRIER set, ctest runtime.no-membarrier).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <thread>
#include <vector>

#include "scc/runtime/LevelMutex.h"

namespace scc {
namespace {

using runtime::LevelMutex;

TEST(LevelMutex, TheFallbackIsTakenWhenAskedFor) {
  // Whichever way this process runs, the handshake below must hold; this only checks that the
  // environment switch reaches the lock (the machines we run on have membarrier).
  EXPECT_EQ(runtime::asymmetricFencesAvailable(), std::getenv("SCC_NO_MEMBARRIER") == nullptr);
}

// Busy-waits 0 to mask steps, chosen by the round: the two sides' offsets sweep the race window.
void spin(int k, int mask) {
  for (int i = 0; i < (k & mask); ++i)
    asm volatile("" ::: "memory");
}

// Waits for a flag of the other thread: spins (the timing is what the test is about), and
// yields now and then in case the other thread shares our core.
template <class Done>
void await(Done done) {
  for (int i = 1; !done(); ++i) {
    if (i % 4096 == 0) std::this_thread::yield();
  }
}

// Dekker litmus test, one round at a time: the holder releases and then reads the poster's
// count; the poster counts and then tries the lock. In every round the poster takes the lock or
// the holder sees the count, else the event would be lost. The lock and the count share a cache
// line, as in Level. With a bare try_lock() in tryLockAfterPosting() x86's store buffer makes
// both miss each other in 44-5,900 of the 100,000 rounds (checked by hand, three runs); on a
// loaded machine the two threads may share a core, the window is never hit and the test proves
// less, but it never fails wrongly.
TEST(LevelMutex, AReleaseAndAPostNeverMissEachOther) {
  constexpr int kRounds = 100000;
  struct {
    LevelMutex mutex;
    std::atomic<int> counted{0};  // the level's queue count
  } level;
  std::atomic<int> round{-1};  // the round the holder has started
  std::atomic<int> posterDone{-1};
  std::atomic<int> holderDone{-1};
  std::vector<unsigned char> posterTook(kRounds), holderSaw(kRounds);

  std::thread holder([&] {
    for (int k = 0; k < kRounds; ++k) {
      level.mutex.lock();
      round.store(k, std::memory_order_release);  // let the poster go
      spin(k * 7, 1023);                          // a varying head start for the poster
      level.mutex.unlock();
      holderSaw[k] = level.counted.load(std::memory_order_seq_cst) != 0 ? 1 : 0;
      holderDone.store(k, std::memory_order_release);
      await([&] { return posterDone.load(std::memory_order_acquire) >= k; });
    }
  });
  for (int k = 0; k < kRounds; ++k) {
    await([&] { return round.load(std::memory_order_acquire) == k; });
    spin(k * 13, 63);
    level.counted.store(1, std::memory_order_seq_cst);
    posterTook[k] = level.mutex.tryLockAfterPosting() ? 1 : 0;
    await([&] { return holderDone.load(std::memory_order_acquire) >= k; });
    if (posterTook[k]) level.mutex.unlock();
    level.counted.store(0, std::memory_order_seq_cst);
    posterDone.store(k, std::memory_order_release);
  }
  holder.join();
  int missed = 0;
  for (int k = 0; k < kRounds; ++k)
    missed += posterTook[k] == 0 && holderSaw[k] == 0;
  EXPECT_EQ(missed, 0) << "rounds in which neither side saw the other, of " << kRounds;
}

// Mutual exclusion and wake-ups: threads that block in lock() while others hold it are woken,
// and no two are ever inside at once.
TEST(LevelMutex, BlockedLockersAreWokenAndExcludeEachOther) {
  constexpr int kThreads = 6;
  constexpr int kIterations = 20000;
  LevelMutex mutex;
  long inside = 0;  // plain: guarded by the mutex (TSan checks it in runtime.tsan)
  std::vector<std::thread> threads;
  threads.reserve(kThreads);
  for (int t = 0; t < kThreads; ++t) {
    threads.emplace_back([&] {
      for (int i = 0; i < kIterations; ++i) {
        mutex.lock();
        ++inside;
        if (i % 64 == 0) std::this_thread::yield();  // hold it a while now and then: others sleep
        mutex.unlock();
      }
    });
  }
  for (std::thread& t : threads)
    t.join();
  EXPECT_EQ(inside, static_cast<long>(kThreads) * kIterations);
}

}  // namespace
}  // namespace scc

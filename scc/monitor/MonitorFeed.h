#pragma once
// What scc run --monitor shows, as the chart's threads report it (runtime::TraceTap): the
// states active now, always exact (with those of remote visits, as their offerers report them
// every 100 ms), and a sample of the trace's records (transitions, events,
// the values of states), at most `recordsPerSecond` of them so that a chart that loops a
// million times a second stays fast. The chart never waits for a page: whether a record is
// taken is an atomic decrement (a thread of the feed refills the allowance every 10 ms, so the
// chart reads no clock), and what is active is copied under a mutex that readers hold for a
// copy, never for I/O.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>
#include <string>
#include <string_view>
#include <thread>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "scc/runtime/TraceTap.h"

namespace scc::monitor {

class MonitorFeed : public runtime::TraceTap {
 public:
  struct Options {
    double recordsPerSecond = 200;  // the sample's rate (a burst of a tenth of it is allowed)
    std::size_t keep = 2000;        // records kept for a page that connects late
  };
  MonitorFeed() : MonitorFeed(Options{}) {}
  explicit MonitorFeed(Options options);
  ~MonitorFeed() override;
  MonitorFeed(const MonitorFeed&) = delete;
  MonitorFeed& operator=(const MonitorFeed&) = delete;

  void entered(const std::string& path) override;
  void left(const std::string& path) override;
  bool wantsRecord(std::string_view kind, std::string_view path) override;
  void record(std::string line) override;
  // The states a remote visit has active, under the remote state's path; shown while it is.
  void remoteActive(const std::string& path, std::vector<std::string> active) override;

  // The state whose values the page shows: its records are taken beyond the sample's rate.
  void select(const std::string& path);
  // The run is over: `summary` (JSON) says how it ended.
  void finish(std::string summary);
  // Paused at a breakpoint: where and with what inputs (JSON); empty when it goes on.
  void setPaused(std::string where);

  struct Snapshot {
    std::uint64_t seq = 0;             // of the newest record
    std::vector<std::string> active;   // paths, sorted
    std::vector<std::string> records;  // those after the `seq` asked for (oldest first)
    std::uint64_t skipped = 0;         // records the sample left out, in all
    std::string finished;              // the summary, once the run is over
    std::string paused;                // where the run is paused (JSON), if it is
  };
  [[nodiscard]] Snapshot since(std::uint64_t seq) const;

 private:
  // What is active, under a spin lock: taken twice per loop by the chart, where a mutex's
  // lock and unlock cost more than the set's own work; the page holds it for one copy.
  class SpinGuard {
   public:
    explicit SpinGuard(std::atomic<bool>& lock) : lock_(lock) {
      while (lock_.exchange(true, std::memory_order_acquire))
        std::this_thread::yield();
    }
    ~SpinGuard() { lock_.store(false, std::memory_order_release); }
    SpinGuard(const SpinGuard&) = delete;
    SpinGuard& operator=(const SpinGuard&) = delete;

   private:
    std::atomic<bool>& lock_;
  };

  Options options_;
  mutable std::atomic<bool> activeLock_{false};
  std::unordered_set<std::string> active_;
  std::unordered_map<std::string, std::vector<std::string>> remote_;  // by the remote state's path
  mutable std::mutex mutex_;                                          // the records and the end
  std::deque<std::string> records_;  // the newest `keep`; the last has number seq_
  std::uint64_t seq_ = 0;
  std::string finished_;
  std::string paused_;
  // The sample: records it may still take, refilled by refiller_.
  std::atomic<std::int64_t> allowance_;
  std::atomic<std::uint64_t> skipped_{0};
  std::atomic<std::size_t> selectedHash_{0};  // of the selected path; 0: none
  std::mutex refillMutex_;
  std::condition_variable refillWake_;
  bool quit_ = false;
  std::thread refiller_;
};

}  // namespace scc::monitor

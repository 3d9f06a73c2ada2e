#include "scc/monitor/MonitorFeed.h"

#include <algorithm>

namespace scc::monitor {

namespace {

constexpr auto kRefillEvery = std::chrono::milliseconds(10);

std::int64_t burstOf(const MonitorFeed::Options& o) {
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(o.recordsPerSecond / 10));
}

std::size_t hashOf(std::string_view path) {
  std::size_t h = std::hash<std::string_view>{}(path);
  return h == 0 ? 1 : h;  // 0 means no selection
}

}  // namespace

MonitorFeed::MonitorFeed(Options options) : options_(options), allowance_(burstOf(options)) {
  refiller_ = std::thread([this] {
    const std::int64_t burst = burstOf(options_);
    const double perRefill =
        options_.recordsPerSecond * std::chrono::duration<double>(kRefillEvery).count();
    double carry = 0;  // fractions of a record, for rates under 100 a second
    std::unique_lock lock(refillMutex_);
    while (!refillWake_.wait_for(lock, kRefillEvery, [this] { return quit_; })) {
      carry += perRefill;
      auto add = static_cast<std::int64_t>(carry);
      carry -= static_cast<double>(add);
      std::int64_t now = allowance_.load(std::memory_order_relaxed);
      // Up to the burst; what the chart took meanwhile is not lost, only capped.
      while (now < burst && !allowance_.compare_exchange_weak(
                                now, std::min(burst, std::max<std::int64_t>(now, 0) + add),
                                std::memory_order_relaxed)) {
      }
    }
  });
}

MonitorFeed::~MonitorFeed() {
  {
    std::lock_guard lock(refillMutex_);
    quit_ = true;
  }
  refillWake_.notify_all();
  refiller_.join();
}

void MonitorFeed::entered(const std::string& path) {
  SpinGuard guard(activeLock_);
  active_.insert(path);
}

void MonitorFeed::left(const std::string& path) {
  SpinGuard guard(activeLock_);
  active_.erase(path);
  if (!remote_.empty()) remote_.erase(path);
}

void MonitorFeed::remoteActive(const std::string& path, std::vector<std::string> active) {
  SpinGuard guard(activeLock_);
  if (active_.contains(path)) remote_[path] = std::move(active);  // else: left meanwhile
}

bool MonitorFeed::wantsRecord(std::string_view kind, std::string_view path) {
  // The selected state's values come whatever the rate: a person is looking at them.
  if (std::size_t selected = selectedHash_.load(std::memory_order_relaxed);
      selected != 0 && kind.starts_with("state.") && hashOf(path) == selected) {
    return true;
  }
  // A load first: once the allowance is spent (a fast chart, most of the time) no atomic
  // read-modify-write is made at all.
  if (allowance_.load(std::memory_order_relaxed) > 0 &&
      allowance_.fetch_sub(1, std::memory_order_relaxed) > 0) {
    return true;
  }
  // Counted without a read-modify-write too: two chart threads at once may lose one; the count
  // is what the page says it left out, not a figure anything depends on.
  skipped_.store(skipped_.load(std::memory_order_relaxed) + 1, std::memory_order_relaxed);
  return false;
}

void MonitorFeed::record(std::string line) {
  std::lock_guard lock(mutex_);
  records_.push_back(std::move(line));
  ++seq_;
  while (records_.size() > options_.keep)
    records_.pop_front();
}

void MonitorFeed::select(const std::string& path) {
  selectedHash_.store(path.empty() ? 0 : hashOf(path), std::memory_order_relaxed);
}

void MonitorFeed::finish(std::string summary) {
  std::lock_guard lock(mutex_);
  finished_ = std::move(summary);
}

void MonitorFeed::setPaused(std::string where) {
  std::lock_guard lock(mutex_);
  paused_ = std::move(where);
}

MonitorFeed::Snapshot MonitorFeed::since(std::uint64_t seq) const {
  Snapshot out;
  {
    std::lock_guard lock(mutex_);
    out.seq = seq_;
    {
      SpinGuard guard(activeLock_);
      out.active.assign(active_.begin(), active_.end());
      for (const auto& [path, active] : remote_) {
        for (const std::string& p : active)
          if (p != path) out.active.push_back(p);
      }
    }
    out.skipped = skipped_.load(std::memory_order_relaxed);
    out.finished = finished_;
    out.paused = paused_;
    std::uint64_t first = seq_ - records_.size() + 1;  // the number of records_.front()
    std::uint64_t from = std::max(first, seq + 1);
    for (std::uint64_t n = from; n <= seq_; ++n)
      out.records.push_back(records_[n - first]);
  }
  std::sort(out.active.begin(), out.active.end());
  return out;
}

}  // namespace scc::monitor

#include "scc/launch/Breakpoints.h"

#include <nlohmann/json.hpp>

#include "scc/json/ValueCodec.h"
#include "scc/runtime/Instance.h"
#include "scc/runtime/StatechartClock.h"

namespace scc::launch {

namespace {

std::string inputsOf(const runtime::Instance& i) {
  nlohmann::json j = nlohmann::json::object();
  const auto& table = i.spec.inputs;
  for (std::size_t k = 0; k < table.size(); ++k) {
    if (i.nextInputs.values[k].isSet())
      j[table.params[k].name] =
          nlohmann::json::parse(json::encodePlainValue(i.nextInputs.values[k]), nullptr, false);
  }
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

}  // namespace

std::vector<std::string> splitBreakStates(const std::vector<std::string>& options) {
  std::vector<std::string> out;
  for (const std::string& o : options) {
    std::size_t start = 0;
    while (start <= o.size()) {
      std::size_t comma = o.find(',', start);
      std::string part =
          o.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
      if (!part.empty()) out.push_back(part);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
  }
  return out;
}

Breakpoints::Breakpoints(std::vector<std::string> states, Time time)
    : time_(time), states_(states.begin(), states.end()) {
  updateArmed();
  if (time_ == Time::Wall) runtime::setStatechartClock([this] { return clockNow(); });
}

Breakpoints::~Breakpoints() {
  if (time_ == Time::Wall) runtime::setStatechartClock({});
}

std::chrono::nanoseconds Breakpoints::clockNow() const {
  auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  auto at = paused_ ? pausedAt_ : now;  // while paused the clock stands at the pause
  return std::chrono::duration_cast<std::chrono::nanoseconds>(at.time_since_epoch() - pausedTotal_);
}

void Breakpoints::setListener(Listener listener) {
  std::lock_guard lock(mutex_);
  listener_ = std::move(listener);
}

bool Breakpoints::matches(const std::string& path) const {
  for (const std::string& s : states_) {
    if (path == s) return true;
    if (path.size() > s.size() && path.ends_with(s) && path[path.size() - s.size() - 1] == '/')
      return true;
  }
  return false;
}

void Breakpoints::beforeEnter(const runtime::Instance& i) {
  if (!armed_.load(std::memory_order_relaxed)) return;
  std::unique_lock lock(mutex_);
  if (released_ || (!stepping_ && !matches(i.path))) return;
  stepping_ = false;
  updateArmed();
  // Other threads may be held already (parallel levels): the clock stopped at the first.
  if (held_++ == 0) {
    paused_ = true;
    pausedAt_ = std::chrono::steady_clock::now();
    if (listener_.time) listener_.time(true);
  }
  std::uint64_t mine = resumes_;
  Listener listener = listener_;
  lock.unlock();
  if (listener.paused) listener.paused(i.path, inputsOf(i));
  lock.lock();
  go_.wait(lock, [&] { return released_ || resumes_ != mine; });
  if (--held_ > 0) return;
  pausedTotal_ += std::chrono::steady_clock::now() - pausedAt_;
  paused_ = false;
  if (listener_.time) listener_.time(false);
  if (released_) return;  // the run is being stopped: nothing goes on
  listener = listener_;
  lock.unlock();
  if (listener.resumed) listener.resumed();
}

void Breakpoints::release() {
  {
    std::lock_guard lock(mutex_);
    released_ = true;
    updateArmed();
  }
  go_.notify_all();
}

void Breakpoints::resume() {
  {
    std::lock_guard lock(mutex_);
    if (!paused_) return;
    ++resumes_;
  }
  go_.notify_all();
}

void Breakpoints::step() {
  {
    std::lock_guard lock(mutex_);
    if (!paused_) return;
    stepping_ = true;
    updateArmed();
    ++resumes_;
  }
  go_.notify_all();
}

void Breakpoints::toggle(const std::string& state) {
  std::lock_guard lock(mutex_);
  if (!states_.erase(state)) states_.insert(state);
  updateArmed();
}

std::vector<std::string> Breakpoints::states() const {
  std::lock_guard lock(mutex_);
  return {states_.begin(), states_.end()};
}

std::chrono::steady_clock::duration Breakpoints::pausedFor() const {
  std::lock_guard lock(mutex_);
  return pausedTotal_ + (paused_ ? std::chrono::steady_clock::now() - pausedAt_
                                 : std::chrono::steady_clock::duration{0});
}

bool Breakpoints::isPaused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

}  // namespace scc::launch

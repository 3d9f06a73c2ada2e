#include "scc/sim/Simulation.h"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>

namespace scc::sim {

namespace {

bool validSpeed(double speed) {
  return speed > 0 && !std::isnan(speed);
}

constexpr auto kMaxLag = std::chrono::milliseconds(100);

}  // namespace

Simulation::Simulation(World& world, double speed) : world_(world), speed_(speed) {
  if (!validSpeed(speed)) throw std::invalid_argument("simulation speed must be positive (or max)");
}

Simulation::~Simulation() {
  stop();
}

void Simulation::start() {
  std::lock_guard lock(mutex_);
  if (running_) return;
  if (thread_.joinable()) thread_.join();  // a thread that ended on an error
  stopping_ = false;
  paused_ = false;
  running_ = true;
  error_ = nullptr;
  anchorStale_ = true;
  thread_ = std::thread([this] { run(); });
}

void Simulation::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  if (thread_.joinable() && thread_.get_id() != std::this_thread::get_id()) thread_.join();
  std::lock_guard lock(mutex_);
  running_ = false;
  progressed_.notify_all();
}

void Simulation::pause() {
  std::lock_guard lock(mutex_);
  paused_ = true;
  changed_.notify_all();
}

void Simulation::resume() {
  std::lock_guard lock(mutex_);
  paused_ = false;
  anchorStale_ = true;
  changed_.notify_all();
}

void Simulation::setSpeed(double speed) {
  if (!validSpeed(speed)) throw std::invalid_argument("simulation speed must be positive (or max)");
  std::lock_guard lock(mutex_);
  speed_ = speed;
  anchorStale_ = true;
  changed_.notify_all();
}

double Simulation::speed() const {
  std::lock_guard lock(mutex_);
  return speed_;
}

bool Simulation::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

bool Simulation::paused() const {
  std::lock_guard lock(mutex_);
  return paused_;
}

void Simulation::reanchor() {
  anchorWall_ = Clock::now();
  anchorSim_ = world_.time();
  anchorStale_ = false;
}

void Simulation::run() {
  try {
    std::unique_lock lock(mutex_);
    while (!stopping_) {
      if (paused_) {
        changed_.wait(lock, [&] { return stopping_ || !paused_; });
        continue;
      }
      if (anchorStale_) reanchor();
      if (!std::isinf(speed_)) {
        // Wall time at which the next step's end is due.
        const double ahead = (world_.time() + world_.stepSize() - anchorSim_) / speed_;
        const auto due = anchorWall_ + std::chrono::duration_cast<Clock::duration>(
                                           std::chrono::duration<double>(ahead));
        const auto now = Clock::now();
        if (now < due) {
          changed_.wait_until(lock, due, [&] { return stopping_ || paused_ || anchorStale_; });
          continue;
        }
        if (now - due > kMaxLag) reanchor();
      }
      lock.unlock();
      world_.step();
      lock.lock();
      if (waiters_ > 0) progressed_.notify_all();
    }
  } catch (...) {
    std::lock_guard lock(mutex_);
    error_ = std::current_exception();
  }
  std::lock_guard lock(mutex_);
  running_ = false;
  progressed_.notify_all();
}

bool Simulation::waitUntil(double simTime, std::chrono::nanoseconds timeout) {
  std::unique_lock lock(mutex_);
  ++waiters_;
  progressed_.wait_for(lock, timeout, [&] { return world_.time() >= simTime || !running_; });
  --waiters_;
  return world_.time() >= simTime;
}

bool Simulation::waitFor(double seconds, std::chrono::nanoseconds timeout) {
  return waitUntil(world_.time() + seconds, timeout);
}

double Simulation::realTimeFactor() const {
  std::lock_guard lock(mutex_);
  if (anchorStale_) return 0;
  const double wall = std::chrono::duration<double>(Clock::now() - anchorWall_).count();
  return wall > 0 ? (world_.time() - anchorSim_) / wall : 0;
}

std::exception_ptr Simulation::error() const {
  std::lock_guard lock(mutex_);
  return error_;
}

Expected<double> parseSimSpeed(std::string_view text) {
  if (text == "max") return Simulation::kMaxSpeed;
  double value = 0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(value) || value <= 0)
    return Error{"--sim-speed: expected a positive number or 'max', not '" + std::string(text) +
                 "'"};
  return value;
}

}  // namespace scc::sim

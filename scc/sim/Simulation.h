#pragma once
// Steps a World on its own thread: at real time (speed 1), N times real time (speed N), or as
// fast as the machine allows (speed kMaxSpeed, `--sim-speed max`, what the tests use). Pacing
// only decides *when* steps run, never what they compute, so the simulated outcome of a given
// command sequence does not depend on the speed (see World.h for what is deterministic).
//
// At a finite speed the runner keeps simulated time on the wall clock's line: it steps while it
// is behind and sleeps while it is ahead. If it falls more than 100 ms behind (the machine is too
// slow for the speed asked), it stops catching up and continues from the current time.
// The World must outlive the Simulation; nothing else may call World::step() while it runs.
#include <chrono>
#include <condition_variable>
#include <exception>
#include <limits>
#include <mutex>
#include <string_view>
#include <thread>

#include "scc/sim/World.h"
#include "scc/support/Expected.h"

namespace scc::sim {

class Simulation {
 public:
  static constexpr double kMaxSpeed = std::numeric_limits<double>::infinity();

  // speed > 0 (times real time) or kMaxSpeed; throws std::invalid_argument otherwise.
  explicit Simulation(World& world, double speed = 1.0);
  ~Simulation();  // stops
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  // Starts the stepping thread (not paused); no-op when it runs.
  void start();
  // Stops and joins the thread after the step in progress; idempotent. Can be started again.
  void stop();
  void pause();
  void resume();
  void setSpeed(double speed);
  [[nodiscard]] double speed() const;
  [[nodiscard]] bool running() const;
  [[nodiscard]] bool paused() const;

  // Blocks until the world's time reaches `simTime` (true), or the simulation is not running or
  // stops, or `timeout` of wall time passes (false, unless the time was reached after all).
  bool waitUntil(double simTime, std::chrono::nanoseconds timeout = std::chrono::hours(24));
  // waitUntil(now + seconds).
  bool waitFor(double seconds, std::chrono::nanoseconds timeout = std::chrono::hours(24));

  // Simulated seconds per wall second since start() or the last resume() or setSpeed().
  [[nodiscard]] double realTimeFactor() const;
  // The exception that ended the thread (a step or an onStep callback threw), or null.
  [[nodiscard]] std::exception_ptr error() const;

 private:
  using Clock = std::chrono::steady_clock;
  void run();
  void reanchor();  // mutex_ held

  World& world_;
  mutable std::mutex mutex_;
  std::condition_variable changed_;     // pause, resume, stop, speed
  std::condition_variable progressed_;  // a step was taken (only notified while someone waits)
  int waiters_ = 0;
  double speed_;
  bool paused_ = false;
  bool stopping_ = false;
  bool running_ = false;
  bool anchorStale_ = true;
  Clock::time_point anchorWall_{};
  double anchorSim_ = 0;
  std::exception_ptr error_;
  std::thread thread_;
};

// "--sim-speed" values: a positive number ("1", "2.5", "20") or "max". The error says why.
Expected<double> parseSimSpeed(std::string_view text);

}  // namespace scc::sim

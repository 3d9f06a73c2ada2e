#pragma once
// scc run --sim-record FILE: the robot's joint angles over simulated time, for checking a
// motion after the run (the waving test counts the waves in it). CSV: a header "t" plus the
// movable joints' names, then one row every 10 ms of simulated time (10 steps at 1 kHz).
#include <fstream>
#include <memory>
#include <string>

#include "scc/sim/World.h"

namespace scc::launch {

class SimRecord {
 public:
  // Writes the header and registers a step callback on `world` (before the simulation starts);
  // null with `error` when the file cannot be written.
  static std::unique_ptr<SimRecord> open(sim::World& world, const std::string& path,
                                         std::string& error);
  // Unregisters the callback and flushes the file.
  ~SimRecord();
  SimRecord(const SimRecord&) = delete;
  SimRecord& operator=(const SimRecord&) = delete;

  static constexpr int kEverySteps = 10;

 private:
  SimRecord(sim::World& world, std::ofstream out) : world_(world), out_(std::move(out)) {}
  void write(const sim::Snapshot& s);
  sim::World& world_;
  std::ofstream out_;  // written only by the stepping thread
  int callback_ = 0;
};

}  // namespace scc::launch

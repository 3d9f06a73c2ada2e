#pragma once
// The simulated robot of a `scc run` (--scene / --robot / --sim-speed): starts the ODE world and
// its components before the chart, gives the chart its component directory and condition
// handler, and reports the robot's state at the end. Kept out of RunCommand.cpp so that a build
// without the simulation (SCC_WITH_SIM=OFF) only swaps this file's implementation.
#include <iosfwd>
#include <memory>
#include <string>

#include "scc/launch/RunOptions.h"
#include "scc/runtime/Statechart.h"

namespace scc::launch {

class SimRun {
 public:
  virtual ~SimRun() = default;
  // Null when the options ask for no simulation, or on an error (then `error` says why).
  static std::unique_ptr<SimRun> start(const RunOptions& options, std::string& error);
  [[nodiscard]] virtual const runtime::ComponentDirectory* components() const = 0;
  // Before chart.start(): conditions and DataField mappings go to the simulated observers.
  virtual void attach(runtime::Statechart& chart) = 0;
  // The simulated observers' condition handler (served to offerers by --sim-offerers).
  [[nodiscard]] virtual runtime::ConditionService& conditions() = 0;
  // For --sim-offerers: publishes the simulated time to the processes started from here on
  // (runtime/SharedClock.h), so that their timeouts run on it too. False with `error` set.
  virtual bool shareClock(std::string& error) = 0;
  // After the run: stops the simulation (reporting a physics error on stderr).
  virtual void stop() = 0;
  // Prints the robot's joints and the objects' positions, after the result.
  virtual void report(std::ostream& out) = 0;
};

}  // namespace scc::launch

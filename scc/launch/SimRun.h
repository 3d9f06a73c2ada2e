#pragma once
// The simulated robot of a `scc run` (--scene / --robot / --sim-speed): starts the ODE world and
// its components before the chart, gives the chart its component directory and condition
// handler, and reports the robot's state at the end. Kept out of RunCommand.cpp so that a build
// without the simulation (SCC_WITH_SIM=OFF) only swaps this file's implementation.
#include <array>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scc/launch/RunOptions.h"
#include "scc/runtime/Statechart.h"

namespace scc::runtime {
class LocalConditionHandler;
}

namespace scc::launch {

// The robot and the objects at the end of a run, for the result file (scc-run(1), RESULT):
// positions in mm, angles in rad (prismatic joints in mm).
struct SimEndState {
  using Point = std::array<double, 3>;
  double time = 0;                // simulated seconds
  std::optional<Point> platform;  // x, y and yaw of a holonomic robot's platform
  std::vector<std::pair<std::string, double>> joints;
  std::vector<std::pair<std::string, Point>> tcps;
  std::vector<std::pair<std::string, Point>> objects;  // the movable ones
};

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
  // The same handler, for what it holds (scc run --monitor shows the installed conditions).
  [[nodiscard]] virtual const runtime::LocalConditionHandler& conditionHandler() const = 0;
  // For --sim-offerers: publishes the simulated time to the processes started from here on
  // (runtime/SharedClock.h), so that their timeouts run on it too. False with `error` set.
  virtual bool shareClock(std::string& error) = 0;
  // A breakpoint holds the chart: the simulated time (the statechart clock) stands still, and
  // the robot with it; resume() steps on from where it stood.
  virtual void pause() = 0;
  virtual void resume() = 0;
  // After the run: stops the simulation (reporting a physics error on stderr).
  virtual void stop() = 0;
  // Prints the robot's joints and the objects' positions, after the result.
  virtual void report(std::ostream& out) = 0;
  // The same in numbers.
  [[nodiscard]] virtual SimEndState endState() const = 0;
};

}  // namespace scc::launch

#pragma once
// Everything `scc run` needs to run statecharts on a simulated robot: the World built from a
// Scene, the Simulation stepping it, the robot's components and observers, and the condition
// handler that the observers feed. As a ComponentDirectory it resolves a group's Proxies by the
// component type the generated getter asks for (the proxy's package prefix does not matter:
// there is one simulated robot).
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "scc/runtime/StatechartContext.h"
#include "scc/runtime/observers/LocalConditionHandler.h"
#include "scc/sim/Simulation.h"
#include "scc/sim/World.h"
#include "scc/sim/units/PushScript.h"
#include "scc/sim/units/Scene.h"
#include "scc/sim/units/SimForceTorqueObserver.h"
#include "scc/sim/units/SimHandUnit.h"
#include "scc/sim/units/SimKinematicUnit.h"
#include "scc/sim/units/SimKinematicUnitObserver.h"
#include "scc/sim/units/SimObjectMemoryObserver.h"
#include "scc/sim/units/SimPlatformUnit.h"
#include "scc/sim/units/SimRobotStateComponent.h"
#include "scc/sim/units/SimSimulator.h"
#include "scc/sim/units/SimTCPControlUnit.h"

namespace scc::sim {

// The robot and the objects at one moment, in numbers (scc run's result file): what
// stateReport() prints. Positions in mm, angles in rad (prismatic joints in mm).
struct SimState {
  double time = 0;  // simulated seconds
  bool holonomic = false;
  float platformX = 0, platformY = 0, platformYaw = 0;  // holonomic robots only
  std::vector<std::pair<std::string, float>> joints;    // URDF order
  std::vector<std::pair<std::string, Eigen::Vector3f>> tcps;
  struct Object {
    std::string name;
    Eigen::Vector3f position;
    std::optional<float> moved;  // from where it was after the first step
  };
  std::vector<Object> objects;  // the movable ones
};

class SimSession : public runtime::ComponentDirectory {
 public:
  // Loads the robot, builds the world (the scene's objects are in place after one step) and
  // the components; the simulation does not run yet. Errors name the file at fault.
  static Expected<std::unique_ptr<SimSession>> open(const Scene& scene, double speed);
  ~SimSession() override;
  SimSession(const SimSession&) = delete;
  SimSession& operator=(const SimSession&) = delete;

  void start() { simulation_->start(); }
  void stop() { simulation_->stop(); }

  [[nodiscard]] World& world() { return *world_; }
  [[nodiscard]] Simulation& simulation() { return *simulation_; }
  [[nodiscard]] runtime::LocalConditionHandler& conditions() { return *conditions_; }
  [[nodiscard]] std::shared_ptr<void> find(std::string_view proxyKey,
                                           std::type_index type) const override;

  // Calls `log` (on the stepping thread) when a hand grasps or releases an object, with a line
  // such as "t=1.234 s: Gripper grasped cube at (390.0, 0.0, 120.0) mm". Before start() only.
  void logGrasps(std::function<void(const std::string&)> log);

  // One line for the user: the robot, its joints and the objects.
  [[nodiscard]] std::string summary() const;
  // The robot's joints, its TCPs' positions and the objects' positions now, one per line, for
  // the end of a run.
  [[nodiscard]] std::string stateReport() const;
  // The same in numbers.
  [[nodiscard]] SimState state() const;

 private:
  SimSession() = default;
  std::map<std::string, Eigen::Vector3f> startPositions_;
  int graspLog_ = 0;  // step callback id, 0 without one
  std::vector<std::string>
      held_;  // per hand, for logGrasps  // movable objects, after the first step
  std::unique_ptr<World> world_;
  std::unique_ptr<PushScript> pushes_;  // the scene's scripted pushes
  std::unique_ptr<Simulation> simulation_;
  // Declared after the world: destroyed first, so the observers' step callbacks go before it.
  std::unique_ptr<runtime::LocalConditionHandler> conditions_;
  std::shared_ptr<SimKinematicUnit> kinematicUnit_;
  std::shared_ptr<SimKinematicUnitObserver> kinematicObserver_;
  std::shared_ptr<SimHandUnit> handUnit_;
  std::shared_ptr<SimPlatformUnit> platformUnit_;
  std::shared_ptr<SimRobotStateComponent> robotState_;
  std::shared_ptr<SimObjectMemoryObserver> objectObserver_;
  std::shared_ptr<SimSimulator> simulator_;
  std::shared_ptr<SimTCPControlUnit> tcpUnit_;
  std::shared_ptr<SimForceTorqueObserver> forceTorqueObserver_;
};

}  // namespace scc::sim

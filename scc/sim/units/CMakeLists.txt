# scc_sim_units: the robot components (units, observers) of a simulated robot, as the statechart
# runtime's components, and the SimSession that `scc run --scene/--robot` starts.
scc_library(scc_sim_units
  SOURCES Scene.cpp SimForceTorqueObserver.cpp SimHandUnit.cpp SimKinematicUnit.cpp SimKinematicUnitObserver.cpp SimObjectMemoryObserver.cpp
          SimRobotStateComponent.cpp SimSession.cpp SimTCPControlUnit.cpp
          PushScript.cpp
  PUBLIC_DEPS scc_sim scc_runtime
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

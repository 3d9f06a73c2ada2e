# scc_sim: the simulation core (ODE world, URDF robot models, forward kinematics, the stepping
# runner). It depends on Eigen, ODE, urdfdom and nlohmann-json only, not on the statechart
# runtime, so the simulated units and observers can be layered on top of it.
pkg_check_modules(ODE REQUIRED IMPORTED_TARGET ode)
find_package(urdfdom REQUIRED CONFIG)

scc_library(scc_sim
  SOURCES RobotModel.cpp UrdfTreeReader.cpp SideFileReader.cpp RobotKinematics.cpp UrdfLines.cpp Snapshot.cpp OdeLibrary.cpp OdePhysics.cpp OdeControllers.cpp OdeRobotBuild.cpp World.cpp Simulation.cpp
  PUBLIC_DEPS Eigen3::Eigen Threads::Threads
  PRIVATE_DEPS PkgConfig::ODE urdfdom::urdfdom_model LibXml2::LibXml2 nlohmann_json::nlohmann_json)

add_subdirectory(units)

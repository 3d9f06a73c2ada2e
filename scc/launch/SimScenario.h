#pragma once
// scc run --scenario FILE.scx: an ArmarX scenario file (the scenario manager's format:
// <scenario name package><application name instance package enabled/>...) says which
// components a run starts. Its applications map to the simulated components
// (KinematicUnitSimulation
// -> KinematicUnit, ...); the runtime's own pieces (XMLRemoteStateOfferer, ConditionHandler,
// SystemObserver) are accepted and need nothing; any other name is an error at its line. The
// robot comes from --scene/--robot, else from the property
// ArmarX.KinematicUnitSimulation.RobotFileName of the application's config file
// (config/<name>[.<instance>].cfg next to the scenario, Ice property syntax).
#include <set>
#include <string>
#include <typeindex>
#include <vector>

#include "scc/support/Expected.h"

namespace scc::launch {

struct SimScenario {
  std::string file;
  std::string name;
  std::vector<std::string> applications;  // enabled ones, in file order
  std::set<std::type_index> components;   // the component interfaces they start
  std::string robotFile;                  // from the config, resolved; empty when none names one
};

// Errors read "FILE:LINE: ..." (or "FILE: ..." for an unreadable file).
Expected<SimScenario> loadSimScenario(const std::string& path);

// The application names scc maps, for messages and the man page.
std::vector<std::string> simScenarioApplications();

}  // namespace scc::launch

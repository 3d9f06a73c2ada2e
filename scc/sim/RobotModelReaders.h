#pragma once
// Internal to scc/sim: RobotModel is read in two parts, the URDF's tree (UrdfTreeReader.cpp) and
// the side file that names the robot's chains, TCPs, hands, sensors and head on that tree
// (SideFileReader.cpp). Each throws ReadError with a message that names the file and the place
// in it; RobotModel::fromStrings turns that into an Error.
#include <stdexcept>
#include <string>

#include "scc/sim/RobotModel.h"

namespace scc::sim {

struct ReadError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// The links and joints of `urdfXml` into `model` (which must be empty).
void readUrdfTree(const std::string& urdfXml, const std::string& urdfName, RobotModel& model);
// The side file's JSON into `model`, whose tree is read already (its names resolve there).
void readSideFile(const std::string& sideJson, const std::string& sideName,
                  const std::string& urdfName, RobotModel& model);

}  // namespace scc::sim

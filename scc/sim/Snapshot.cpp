#include "scc/sim/Snapshot.h"

#include <stdexcept>

namespace scc::sim {

namespace {

int find(const std::unordered_map<std::string, int>& index, const std::string& name,
         const char* what) {
  const auto it = index.find(name);
  if (it == index.end())
    throw std::out_of_range(std::string("no ") + what + " '" + name + "' in the simulation");
  return it->second;
}

void fill(std::unordered_map<std::string, int>& index, const std::vector<std::string>& names) {
  index.clear();
  for (std::size_t i = 0; i < names.size(); ++i)
    index.emplace(names[i], int(i));
}

std::map<std::string, float> byName(const std::vector<std::string>& names,
                                    const std::vector<float>& values) {
  std::map<std::string, float> result;
  for (std::size_t i = 0; i < names.size() && i < values.size(); ++i)
    result.emplace(names[i], values[i]);
  return result;
}

}  // namespace

void SnapshotLayout::buildIndex() {
  fill(jointIndex, joints);
  fill(linkIndex, links);
  fill(objectIndex, objects);
  fill(handIndex, hands);
  fill(sensorIndex, forceTorqueSensors);
}

float Snapshot::jointAngle(const std::string& joint) const {
  return jointAngles.at(std::size_t(find(layout->jointIndex, joint, "joint")));
}
float Snapshot::jointVelocity(const std::string& joint) const {
  return jointVelocities.at(std::size_t(find(layout->jointIndex, joint, "joint")));
}
float Snapshot::jointTorque(const std::string& joint) const {
  return jointTorques.at(std::size_t(find(layout->jointIndex, joint, "joint")));
}
Eigen::Matrix4f Snapshot::linkPose(const std::string& link) const {
  return linkPoses.at(std::size_t(find(layout->linkIndex, link, "link")));
}
const HandState& Snapshot::hand(const std::string& hand) const {
  return hands.at(std::size_t(find(layout->handIndex, hand, "hand")));
}
const Wrench& Snapshot::forceTorqueReading(const std::string& sensor) const {
  return forceTorque.at(std::size_t(find(layout->sensorIndex, sensor, "force/torque sensor")));
}

std::optional<Eigen::Matrix4f> Snapshot::objectPose(const std::string& object) const {
  const auto it = layout->objectIndex.find(object);
  if (it == layout->objectIndex.end() || std::size_t(it->second) >= objectPoses.size())
    return std::nullopt;
  return objectPoses[std::size_t(it->second)];
}

std::string Snapshot::attachedObject(const std::string& handName) const {
  const int object = hand(handName).attachedObject;
  return object >= 0 ? layout->objects.at(std::size_t(object)) : std::string();
}

std::map<std::string, float> Snapshot::jointAngleMap() const {
  return byName(layout->joints, jointAngles);
}
std::map<std::string, float> Snapshot::jointVelocityMap() const {
  return byName(layout->joints, jointVelocities);
}
std::map<std::string, float> Snapshot::jointTorqueMap() const {
  return byName(layout->joints, jointTorques);
}

}  // namespace scc::sim

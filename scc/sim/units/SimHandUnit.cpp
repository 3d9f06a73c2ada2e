#include "scc/sim/units/SimHandUnit.h"

#include <cmath>
#include <stdexcept>

namespace scc::sim {

namespace {

const Hand& findHand(const RobotModel& model, const std::string& hand) {
  const auto it = model.hands().find(hand);
  if (it == model.hands().end())
    throw std::invalid_argument("HandUnit: robot '" + model.name() + "' has no hand '" + hand +
                                "'");
  return it->second;
}

}  // namespace

std::vector<std::string> SimHandUnit::hands() const {
  std::vector<std::string> names;
  for (const auto& [name, hand] : world_.robot()->hands())
    names.push_back(name);
  return names;
}

std::vector<std::string> SimHandUnit::shapeNames(const std::string& hand) const {
  std::vector<std::string> names{"Open", "Closed"};
  for (const auto& [name, values] : findHand(*world_.robot(), hand).shapes)
    names.push_back(name);
  return names;
}

bool SimHandUnit::isClosed(const std::string& hand) const {
  findHand(*world_.robot(), hand);
  bool closed = false;
  world_.readSnapshot([&](const Snapshot& s) { closed = s.hand(hand).closed; });
  return closed;
}

bool SimHandUnit::isOpen(const std::string& hand) const {
  const RobotModel& model = *world_.robot();
  const Hand& h = findHand(model, hand);
  bool open = true;
  world_.readSnapshot([&](const Snapshot& s) {
    if (s.hand(hand).command != HandState::Command::Open || s.hand(hand).attachedObject >= 0) {
      open = false;
      return;
    }
    for (std::size_t f = 0; f < h.fingerJoints.size(); ++f) {
      const Joint& j = model.joints()[std::size_t(h.fingerJoints[f])];
      const float tolerance = j.type == JointType::Prismatic ? 0.5f : 0.02f;  // mm or rad
      if (std::abs(s.jointAngle(j.name) - h.open[f]) > tolerance) open = false;
    }
  });
  return open;
}

std::string SimHandUnit::heldObject(const std::string& hand) const {
  findHand(*world_.robot(), hand);
  std::string held;
  world_.readSnapshot([&](const Snapshot& s) { held = s.attachedObject(hand); });
  return held;
}

}  // namespace scc::sim

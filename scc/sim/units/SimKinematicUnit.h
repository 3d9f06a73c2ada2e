#pragma once
// KinematicUnit over a simulated World: commands go to the world's queue and take effect at the
// next step. Unknown joints are an error (std::invalid_argument naming the joint and the robot),
// so a skill with a typo fails at once instead of waiting for a joint that never moves.
#include <memory>
#include <mutex>
#include <set>

#include "scc/runtime/components/KinematicUnit.h"
#include "scc/sim/World.h"

namespace scc::sim {

class SimKinematicUnit : public components::KinematicUnit {
 public:
  explicit SimKinematicUnit(World& world) : world_(world) {}

  [[nodiscard]] std::vector<std::string> jointNames() const override;
  void requestJoints(const std::vector<std::string>& joints) override;
  void releaseJoints(const std::vector<std::string>& joints) override;
  void switchControlMode(const std::map<std::string, components::ControlMode>& modes) override;
  void setJointAngles(const std::map<std::string, float>& angles) override;
  void setJointVelocities(const std::map<std::string, float>& velocities) override;
  void setJointTorques(const std::map<std::string, float>& torques) override;

 private:
  void check(const std::string& joint) const;
  World& world_;
  // Requests are bookkeeping only: the simulation has a single user, so nobody is refused.
  mutable std::mutex mutex_;
  std::set<std::string> requested_;
};

}  // namespace scc::sim

// MoveJoints' velocity mode, apart from the state: drive joints at given velocities, each until
// it reaches (or passes) its target, where it switches to position control holding the target;
// or, without targets, for a duration, after which every joint holds where it is.
#pragma once

#include <map>
#include <memory>
#include <set>
#include <string>

#include "scc/runtime/components/KinematicUnit.h"
#include "scc/runtime/components/KinematicUnitObserver.h"

namespace MotionControlGroup {

class JointVelocityDrive {
 public:
  JointVelocityDrive(std::shared_ptr<::scc::components::KinematicUnit> unit,
                     std::shared_ptr<::scc::components::KinematicUnitObserver> observer,
                     std::map<std::string, float> velocities, std::map<std::string, float> targets,
                     float tolerance);

  // Empty when the inputs fit together, else why not (a target without a velocity, a velocity
  // that moves a joint away from its target, a zero velocity towards a target).
  [[nodiscard]] std::string check() const;
  // Requests the joints and starts them (an unknown joint throws).
  void start();
  // Stops the joints that reached or passed their targets; true once every joint with a target
  // holds it. Call it often (every few ms): a joint overshoots by its velocity times the delay.
  bool update();
  // Every joint that still moves holds where it is now; the request ends.
  void stop();
  // Joints that moved less than half of velocity * seconds from their start angle (blocked by a
  // limit or a contact), as "joint moved a of b" parts for a reason; empty when none.
  [[nodiscard]] std::string shortfall(double seconds) const;
  // The joints with a target not within tolerance of it now, as "joint at a (target b)" parts.
  [[nodiscard]] std::string offTarget() const;

 private:
  std::shared_ptr<::scc::components::KinematicUnit> unit_;
  std::shared_ptr<::scc::components::KinematicUnitObserver> observer_;
  std::map<std::string, float> velocities_, targets_, start_;
  float tolerance_;
  std::set<std::string> moving_;
};

}  // namespace MotionControlGroup

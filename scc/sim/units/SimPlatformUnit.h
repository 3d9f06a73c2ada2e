#pragma once
// PlatformUnit over a simulated World's holonomic platform. moveTo's accuracies are checked by
// the caller (the world's controller stops within 1 mm and 1 mrad, see World.h).
#include "scc/runtime/components/PlatformUnit.h"
#include "scc/sim/World.h"

namespace scc::sim {

class SimPlatformUnit : public components::PlatformUnit {
 public:
  explicit SimPlatformUnit(World& world) : world_(world) {}
  void move(float vx, float vy, float omega) override { world_.setPlatformVelocity(vx, vy, omega); }
  void moveTo(float x, float y, float yaw, float, float) override {
    world_.setPlatformTarget(x, y, yaw);
  }
  void stop() override { world_.stopPlatform(); }

 private:
  World& world_;
};

}  // namespace scc::sim

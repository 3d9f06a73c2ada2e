#pragma once
// A holonomic mobile platform: velocities (mm/s, rad/s) or a target pose in the world.
namespace scc::components {

class PlatformUnit {
 public:
  virtual ~PlatformUnit() = default;
  virtual void move(float vx, float vy, float omega) = 0;
  virtual void moveTo(float x, float y, float yaw, float positionalAccuracy,
                      float orientationalAccuracy) = 0;
  virtual void stop() = 0;
};

}  // namespace scc::components

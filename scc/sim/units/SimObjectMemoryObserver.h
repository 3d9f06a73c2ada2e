#pragma once
// ObjectMemoryObserver of a simulated world: where the (movable) objects are. Channel = object,
// datafields x, y, z (float, mm, global frame), updated every `period` steps; objects added
// later have no datafields (conditions need them declared up front), but objectPose() knows them.
#include <map>
#include <memory>

#include "scc/runtime/components/ObjectMemoryObserver.h"
#include "scc/sim/World.h"
#include "scc/sim/units/ObserverBacked.h"

namespace scc::sim {

class SimObjectMemoryObserver : public ObserverBacked<components::ObjectMemoryObserver> {
 public:
  SimObjectMemoryObserver(World& world, std::string name = "ObjectMemoryObserver", int period = 10);
  ~SimObjectMemoryObserver() override;
  SimObjectMemoryObserver(const SimObjectMemoryObserver&) = delete;
  SimObjectMemoryObserver& operator=(const SimObjectMemoryObserver&) = delete;

  [[nodiscard]] std::vector<std::string> objects() const override;
  [[nodiscard]] std::optional<Eigen::Matrix4f> objectPose(const std::string& object) const override;

 private:
  struct Fields {
    std::uint32_t x = 0, y = 0, z = 0;
  };
  void update(const Snapshot& s);
  World& world_;
  int period_;
  std::map<std::string, Fields> fields_;  // set before the callback is registered, then read only
  int callback_ = 0;
};

}  // namespace scc::sim

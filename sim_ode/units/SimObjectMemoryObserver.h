#pragma once
// ObjectMemoryObserver of a simulated world: where the (movable) objects are. Channel = object,
// datafields x, y, z (float, mm, global frame), updated every `period` steps; objects added
// later have no datafields (conditions need them declared up front), but objectPose() knows them.
#include <map>
#include <memory>

#include "runtime/components/ObjectMemoryObserver.h"
#include "runtime/observers/ObserverBase.h"
#include "sim_ode/World.h"

namespace scc::sim {

class SimObjectMemoryObserver : public components::ObjectMemoryObserver {
 public:
  SimObjectMemoryObserver(World& world, std::string name = "ObjectMemoryObserver", int period = 10);
  ~SimObjectMemoryObserver() override;
  SimObjectMemoryObserver(const SimObjectMemoryObserver&) = delete;
  SimObjectMemoryObserver& operator=(const SimObjectMemoryObserver&) = delete;

  [[nodiscard]] std::shared_ptr<runtime::ObserverBase> observer() const { return observer_; }

  [[nodiscard]] std::vector<std::string> objects() const override;
  [[nodiscard]] std::optional<Eigen::Matrix4f> objectPose(const std::string& object) const override;

  [[nodiscard]] std::string observerName() const override { return observer_->observerName(); }
  [[nodiscard]] std::vector<std::string> channels() const override { return observer_->channels(); }
  [[nodiscard]] std::vector<std::string> datafields(const std::string& channel) const override {
    return observer_->datafields(channel);
  }
  [[nodiscard]] std::optional<model::Value> getDatafield(
      const std::string& channel, const std::string& datafield) const override {
    return observer_->getDatafield(channel, datafield);
  }

 private:
  struct Fields {
    std::uint32_t x = 0, y = 0, z = 0;
  };
  void update(const Snapshot& s);
  World& world_;
  std::shared_ptr<runtime::ObserverBase> observer_;
  int period_;
  std::map<std::string, Fields> fields_;  // set before the callback is registered, then read only
  int callback_ = 0;
};

}  // namespace scc::sim

#include "scc/sim/units/SimObjectMemoryObserver.h"

#include <stdexcept>

namespace scc::sim {

SimObjectMemoryObserver::SimObjectMemoryObserver(World& world, std::string name, int period)
    : ObserverBacked(std::move(name)), world_(world), period_(period) {
  if (period_ < 1) throw std::invalid_argument("observer period must be at least one step");
  const Snapshot s = world_.snapshot();
  for (std::size_t i = 0; i < s.layout->objects.size(); ++i) {
    if (s.layout->objectIsStatic[i]) continue;
    const std::string& object = s.layout->objects[i];
    const Eigen::Vector3f p = s.objectPoses[i].topRightCorner<3, 1>();
    fields_[object] = {observer_->declare(object, "x", model::Value(p.x())),
                       observer_->declare(object, "y", model::Value(p.y())),
                       observer_->declare(object, "z", model::Value(p.z()))};
  }
  callback_ = world_.onStep([this](const Snapshot& snapshot) { update(snapshot); });
}

SimObjectMemoryObserver::~SimObjectMemoryObserver() {
  world_.removeOnStep(callback_);
}

void SimObjectMemoryObserver::update(const Snapshot& s) {
  if (s.step % std::uint64_t(period_) != 0 || fields_.empty()) return;
  for (const auto& [object, f] : fields_) {
    const auto pose = s.objectPose(object);
    if (!pose) continue;  // removed
    observer_->set(f.x, model::Value((*pose)(0, 3)));
    observer_->set(f.y, model::Value((*pose)(1, 3)));
    observer_->set(f.z, model::Value((*pose)(2, 3)));
  }
  observer_->publish();
}

std::vector<std::string> SimObjectMemoryObserver::objects() const {
  std::vector<std::string> names;
  world_.readSnapshot([&](const Snapshot& s) {
    for (std::size_t i = 0; i < s.layout->objects.size(); ++i)
      if (!s.layout->objectIsStatic[i]) names.push_back(s.layout->objects[i]);
  });
  return names;
}

std::optional<Eigen::Matrix4f> SimObjectMemoryObserver::objectPose(
    const std::string& object) const {
  std::optional<Eigen::Matrix4f> pose;
  world_.readSnapshot([&](const Snapshot& s) { pose = s.objectPose(object); });
  return pose;
}

}  // namespace scc::sim

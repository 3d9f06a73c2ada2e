// The observers over Ice: the datafields of every observer (Observer), and each observer's
// own reads (joint snapshots, forces and torques, object poses). Conditions are installed
// through the condition handler instead (Conditions.ice, IceConditions.h).
#include "scc/wire/ComponentAdapters.h"
#include "scc/wire/ComponentWire.h"

namespace scc::wire {

namespace {

// Observer's part of a servant of the Slice interface `Base` for the C++ observer `Cpp`.
template <typename Base, typename Cpp>
class ObserverServant : public Base {
 public:
  explicit ObserverServant(std::shared_ptr<Cpp> o) : o_(std::move(o)) {}
  std::string observerName(const Ice::Current&) override { return o_->observerName(); }
  Ice::StringSeq channels(const Ice::Current&) override { return o_->channels(); }
  Ice::StringSeq datafields(std::string channel, const Ice::Current&) override {
    return o_->datafields(channel);
  }
  Ice::optional<TypedValue> getDatafield(std::string channel, std::string datafield,
                                         const Ice::Current&) override {
    std::optional<model::Value> v = o_->getDatafield(channel, datafield);
    if (!v) return Ice::nullopt;
    return toIce(*v);
  }

 protected:
  std::shared_ptr<Cpp> o_;
};

// Observer's part of a client: the C++ observer `Cpp` over the proxy `Prx`.
template <typename Cpp, typename Prx>
class ObserverClient : public Cpp {
 public:
  ObserverClient(std::shared_ptr<Prx> p, const char* name) : p_(std::move(p)), name_(name) {}
  std::string observerName() const override {
    return remoteCall(name_, "observerName", [&] { return p_->observerName(); });
  }
  std::vector<std::string> channels() const override {
    return remoteCall(name_, "channels", [&] { return p_->channels(); });
  }
  std::vector<std::string> datafields(const std::string& channel) const override {
    return remoteCall(name_, "datafields", [&] { return p_->datafields(channel); });
  }
  std::optional<model::Value> getDatafield(const std::string& channel,
                                           const std::string& datafield) const override {
    Ice::optional<TypedValue> v =
        remoteCall(name_, "getDatafield", [&] { return p_->getDatafield(channel, datafield); });
    if (!v) return std::nullopt;
    return toValue(*v);
  }

 protected:
  std::shared_ptr<Prx> p_;
  const char* name_;
};

class KinematicUnitObserverServant
    : public ObserverServant<KinematicUnitObserver, components::KinematicUnitObserver> {
 public:
  using ObserverServant::ObserverServant;
  FloatMap jointAngles(const Ice::Current&) override { return o_->jointAngles(); }
  FloatMap jointVelocities(const Ice::Current&) override { return o_->jointVelocities(); }
  FloatMap jointTorques(const Ice::Current&) override { return o_->jointTorques(); }
};

class KinematicUnitObserverClient
    : public ObserverClient<components::KinematicUnitObserver, KinematicUnitObserverPrx> {
 public:
  explicit KinematicUnitObserverClient(std::shared_ptr<KinematicUnitObserverPrx> p)
      : ObserverClient(std::move(p), "KinematicUnitObserver") {}
  std::map<std::string, float> jointAngles() const override {
    return remoteCall(name_, "jointAngles", [&] { return p_->jointAngles(); });
  }
  std::map<std::string, float> jointVelocities() const override {
    return remoteCall(name_, "jointVelocities", [&] { return p_->jointVelocities(); });
  }
  std::map<std::string, float> jointTorques() const override {
    return remoteCall(name_, "jointTorques", [&] { return p_->jointTorques(); });
  }
};

class ForceTorqueObserverServant
    : public ObserverServant<ForceTorqueObserver, components::ForceTorqueObserver> {
 public:
  using ObserverServant::ObserverServant;
  Vector3f force(std::string sensor, const Ice::Current&) override {
    return served([&] { return toIce(o_->force(sensor)); });
  }
  Vector3f torque(std::string sensor, const Ice::Current&) override {
    return served([&] { return toIce(o_->torque(sensor)); });
  }
};

class ForceTorqueObserverClient
    : public ObserverClient<components::ForceTorqueObserver, ForceTorqueObserverPrx> {
 public:
  explicit ForceTorqueObserverClient(std::shared_ptr<ForceTorqueObserverPrx> p)
      : ObserverClient(std::move(p), "ForceTorqueObserver") {}
  Eigen::Vector3f force(const std::string& sensor) const override {
    return remoteCall(name_, "force", [&] { return toEigen(p_->force(sensor)); });
  }
  Eigen::Vector3f torque(const std::string& sensor) const override {
    return remoteCall(name_, "torque", [&] { return toEigen(p_->torque(sensor)); });
  }
};

class ObjectMemoryObserverServant
    : public ObserverServant<ObjectMemoryObserver, components::ObjectMemoryObserver> {
 public:
  using ObserverServant::ObserverServant;
  Ice::StringSeq objects(const Ice::Current&) override { return o_->objects(); }
  Ice::optional<Pose> objectPose(std::string object, const Ice::Current&) override {
    std::optional<Eigen::Matrix4f> pose = o_->objectPose(object);
    if (!pose) return Ice::nullopt;
    return toIce(*pose);
  }
};

class ObjectMemoryObserverClient
    : public ObserverClient<components::ObjectMemoryObserver, ObjectMemoryObserverPrx> {
 public:
  explicit ObjectMemoryObserverClient(std::shared_ptr<ObjectMemoryObserverPrx> p)
      : ObserverClient(std::move(p), "ObjectMemoryObserver") {}
  std::vector<std::string> objects() const override {
    return remoteCall(name_, "objects", [&] { return p_->objects(); });
  }
  std::optional<Eigen::Matrix4f> objectPose(const std::string& object) const override {
    Ice::optional<Pose> pose =
        remoteCall(name_, "objectPose", [&] { return p_->objectPose(object); });
    if (!pose) return std::nullopt;
    return toEigen(*pose);
  }
};

}  // namespace

std::shared_ptr<Ice::Object> makeKinematicUnitObserverServant(
    std::shared_ptr<components::KinematicUnitObserver> o) {
  return std::make_shared<KinematicUnitObserverServant>(std::move(o));
}
std::shared_ptr<components::KinematicUnitObserver> makeKinematicUnitObserverClient(
    std::shared_ptr<KinematicUnitObserverPrx> proxy) {
  return std::make_shared<KinematicUnitObserverClient>(std::move(proxy));
}

std::shared_ptr<Ice::Object> makeForceTorqueObserverServant(
    std::shared_ptr<components::ForceTorqueObserver> o) {
  return std::make_shared<ForceTorqueObserverServant>(std::move(o));
}
std::shared_ptr<components::ForceTorqueObserver> makeForceTorqueObserverClient(
    std::shared_ptr<ForceTorqueObserverPrx> proxy) {
  return std::make_shared<ForceTorqueObserverClient>(std::move(proxy));
}

std::shared_ptr<Ice::Object> makeObjectMemoryObserverServant(
    std::shared_ptr<components::ObjectMemoryObserver> o) {
  return std::make_shared<ObjectMemoryObserverServant>(std::move(o));
}
std::shared_ptr<components::ObjectMemoryObserver> makeObjectMemoryObserverClient(
    std::shared_ptr<ObjectMemoryObserverPrx> proxy) {
  return std::make_shared<ObjectMemoryObserverClient>(std::move(proxy));
}

}  // namespace scc::wire
